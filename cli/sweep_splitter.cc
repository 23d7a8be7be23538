#include "cli/sweep_splitter.h"

#include "slam/imu_compensator.h"

namespace nodlab::cli {

SweepSplitter::SweepSplitter(const slam::SlamConfig& config, const sensors::LidarMount& mount)
    : config_(config), assembler_(config.sweeps, mount) {}

void SweepSplitter::AddImu(const sensors::ImuSample& sample) {
  const double t = sample.t_s + config_.imu.time_offset_s;
  if (imu_count_ > 0 && t <= imu_last_s_) return;
  if (imu_count_++ == 0) imu_first_s_ = t;
  imu_last_s_ = t;
  Process();
}

void SweepSplitter::AddServo(const sensors::ServoSample& sample) {
  assembler_.AddServo(sample);
  Process();
}

void SweepSplitter::AddScan(const sensors::LidarScan& scan) {
  assembler_.AddScan(scan);
  Process();
}

void SweepSplitter::Process() {
  const auto covered = [this](double t_s) {
    return !config_.use_imu || slam::ImuSpanCovers(imu_first_s_, imu_last_s_, imu_count_,
                                                   config_.imu.hold_before_first_s, t_s);
  };
  while (std::optional<slam::SweepItem> item = assembler_.Next(covered)) Take(*item);
}

void SweepSplitter::Take(const slam::SweepItem& item) {
  if (item.kind == slam::SweepItem::Kind::kSweepEnd) {
    RawSweep sweep = open_ ? std::move(*open_) : RawSweep{};
    open_.reset();
    sweep.index = next_index_++;
    sweep.slam_t0_s = item.t0_s;
    sweep.slam_t1_s = item.t1_s;
    if (sweep.scans == 0) {
      sweep.t_start_s = item.t0_s;
      sweep.t_end_s = item.t1_s;
    }
    done_.push_back(std::move(sweep));
    return;
  }
  if (!open_) open_.emplace();
  open_->slam_t0_s = item.t0_s;
  if (!item.line) return;
  RawSweep& sweep = *open_;
  if (sweep.scans++ == 0) sweep.t_start_s = item.scan.t_s;
  sweep.t_end_s = item.scan.StepTime(item.scan.step_count() - 1);
  for (const slam::ScanPoint& p : item.line->points) {
    sweep.points.push_back({p.p_body, p.t_s, item.scan.Intensity(p.step)});
  }
}

void SweepSplitter::Finish() {
  if (std::optional<slam::SweepItem> end = assembler_.Finish()) Take(*end);
  open_.reset();
}

std::vector<RawSweep> SweepSplitter::TakeSweeps() {
  std::vector<RawSweep> out = std::move(done_);
  done_.clear();
  return out;
}

}  // namespace nodlab::cli
