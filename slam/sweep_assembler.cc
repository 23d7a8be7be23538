#include "slam/sweep_assembler.h"

#include <utility>

namespace nodlab::slam {

SweepAssembler::SweepAssembler(const SweepAssemblerConfig& config, const sensors::LidarMount& mount)
    : config_(config),
      mount_(mount),
      servo_(config.encoder_latency_s),
      detector_(config.reversal_hysteresis_rad) {}

void SweepAssembler::AddServo(const sensors::ServoSample& sample) {
  if (!servo_.Add(sample)) return;
  const double latched_s = sample.t_s - config_.encoder_latency_s;
  if (auto reversal = detector_.Add(latched_s, sensors::Ax18a::TickToRad(sample.position_tick))) {
    reversals_.push_back(*reversal);
  }
}

void SweepAssembler::AddScan(const sensors::LidarScan& scan) { pending_.push_back(scan); }

bool SweepAssembler::Ready(const sensors::LidarScan& scan,
                           const std::function<bool(double)>& covered) const {
  const double end_s = scan.StepTime(scan.step_count() - 1);
  return servo_.latest_s() >= end_s + config_.reversal_certainty_s && covered(end_s);
}

// A boundary not after the open sweep's start only moves that start (its lines stay).
void SweepAssembler::EndSweep(double t1_s) {
  if (sweep_open_ && t1_s > sweep_t0_s_) {
    SweepItem end;
    end.kind = SweepItem::Kind::kSweepEnd;
    end.t0_s = sweep_t0_s_;
    end.t1_s = t1_s;
    ready_.push_back(std::move(end));
    servo_.DropBefore(t1_s - 1.0);
  }
}

bool SweepAssembler::HasNext(const std::function<bool(double)>& covered) const {
  return !ready_.empty() || (!pending_.empty() && Ready(pending_.front(), covered));
}

std::optional<SweepItem> SweepAssembler::Next(const std::function<bool(double)>& covered) {
  if (ready_.empty() && !pending_.empty() && Ready(pending_.front(), covered)) {
    SweepItem item;
    item.scan = std::move(pending_.front());
    pending_.pop_front();
    const double mid_s = item.scan.StepTime(item.scan.step_count() / 2);
    while (!reversals_.empty() && reversals_.front() <= mid_s) {
      EndSweep(reversals_.front());
      sweep_open_ = true;
      sweep_t0_s_ = reversals_.front();
      reversals_.pop_front();
    }
    if (!sweep_open_) {
      sweep_open_ = true;
      sweep_t0_s_ = item.scan.t_s;
    }
    item.t0_s = sweep_t0_s_;
    item.line = AssembleScanLine(item.scan, servo_, mount_, beams_, config_.assembly);
    if (item.line) {
      last_line_end_s_ = item.line->points.empty() ? item.line->t_s : item.line->points.back().t_s;
    }
    ready_.push_back(std::move(item));
  }
  if (ready_.empty()) return std::nullopt;
  SweepItem next = std::move(ready_.front());
  ready_.pop_front();
  return next;
}

std::optional<SweepItem> SweepAssembler::Finish() {
  EndSweep(last_line_end_s_);
  sweep_open_ = false;
  if (ready_.empty()) return std::nullopt;
  SweepItem end = std::move(ready_.back());
  ready_.clear();
  return end;
}

}  // namespace nodlab::slam
