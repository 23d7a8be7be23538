#include "cli/sweep_splitter.h"

#include "slam/scan_line.h"

namespace nodlab::cli {

SweepSplitter::SweepSplitter(const slam::SlamConfig& config, const sensors::LidarMount& mount)
    : config_(config),
      mount_(mount),
      servo_(config.encoder_latency_s),
      detector_(config.reversal_hysteresis_rad) {}

void SweepSplitter::AddImu(const sensors::ImuSample& sample) {
  const double t = sample.t_s + config_.imu.time_offset_s;
  if (imu_count_ > 0 && t <= imu_last_s_) return;
  if (imu_count_++ == 0) imu_first_s_ = t;
  imu_last_s_ = t;
  Process();
}

void SweepSplitter::AddServo(const sensors::ServoSample& sample) {
  if (!servo_.Add(sample)) return;
  const double latched_s = sample.t_s - config_.encoder_latency_s;
  if (auto reversal = detector_.Add(latched_s, sensors::Ax18a::TickToRad(sample.position_tick))) {
    reversals_.push_back(*reversal);
  }
  Process();
}

void SweepSplitter::AddScan(const sensors::LidarScan& scan) {
  pending_.push_back(scan);
  Process();
}

bool SweepSplitter::Ready(const sensors::LidarScan& scan) const {
  const double end_s = scan.StepTime(scan.step_count() - 1);
  if (servo_.latest_s() < end_s + config_.reversal_certainty_s) return false;
  return !config_.use_imu || (imu_count_ >= 2 && end_s >= imu_first_s_ && end_s <= imu_last_s_);
}

void SweepSplitter::Process() {
  while (!pending_.empty() && Ready(pending_.front())) {
    const sensors::LidarScan scan = std::move(pending_.front());
    pending_.pop_front();
    const double mid_s = scan.StepTime(scan.step_count() / 2);
    while (!reversals_.empty() && reversals_.front() <= mid_s) {
      if (open_) Close(reversals_.front());
      if (!open_) open_.emplace();
      open_->slam_t0_s = reversals_.front();
      reversals_.pop_front();
    }
    if (!open_) {
      open_.emplace();
      open_->slam_t0_s = scan.t_s;
    }
    AddLine(scan);
  }
}

void SweepSplitter::AddLine(const sensors::LidarScan& scan) {
  const std::optional<slam::ScanLine> line =
      slam::AssembleScanLine(scan, servo_, mount_, config_.assembly);
  if (!line) return;
  RawSweep& sweep = *open_;
  if (sweep.scans++ == 0) sweep.t_start_s = scan.t_s;
  sweep.t_end_s = scan.StepTime(scan.step_count() - 1);
  for (const slam::ScanPoint& p : line->points) {
    sweep.points.push_back({p.p_body, p.t_s, scan.Intensity(p.step)});
  }
  last_line_end_s_ = line->points.empty() ? line->t_s : line->points.back().t_s;
}

// As slam::Loam::FinishSweep: a boundary not after the sweep's start leaves it open (the caller
// then moves its start).
void SweepSplitter::Close(double t1_s) {
  if (t1_s <= open_->slam_t0_s) return;
  RawSweep sweep = std::move(*open_);
  open_.reset();
  sweep.index = next_index_++;
  sweep.slam_t1_s = t1_s;
  if (sweep.scans == 0) {
    sweep.t_start_s = sweep.slam_t0_s;
    sweep.t_end_s = t1_s;
  }
  done_.push_back(std::move(sweep));
  servo_.DropBefore(t1_s - 1.0);
}

void SweepSplitter::Finish() {
  if (open_) Close(last_line_end_s_);
  open_.reset();
}

std::vector<RawSweep> SweepSplitter::TakeSweeps() {
  std::vector<RawSweep> out = std::move(done_);
  done_.clear();
  return out;
}

}  // namespace nodlab::cli
