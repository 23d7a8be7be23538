// A hook that lets a caller time the SLAM core's stages without the core reading a clock: the
// benchmark's observer reads one, a flight build passes none.
//
// Threads: a stage's Begin and End come from the thread that runs the stage, so a thread CPU
// clock read in them times that stage's work. In lockstep that is always the caller's thread. In
// the threaded mode, kMapping's come from the mapping worker's thread, while the caller's thread
// may be inside kFeatures or kOdometry: an observer keeps what it records for kMapping apart from
// the rest, and reads it from the caller's thread only after Loam::Finish (or synchronises).
#pragma once

namespace nodlab::slam {

enum class SlamStage { kFeatures, kOdometry, kMapping };
constexpr int kSlamStageCount = 3;

class StageObserver {
 public:
  virtual ~StageObserver() = default;
  virtual void Begin(SlamStage stage) = 0;
  virtual void End(SlamStage stage) = 0;
};

// Begin on construction, End on destruction; nothing without an observer.
class StageScope {
 public:
  StageScope(StageObserver* observer, SlamStage stage) : observer_(observer), stage_(stage) {
    if (observer_) observer_->Begin(stage_);
  }
  ~StageScope() {
    if (observer_) observer_->End(stage_);
  }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  StageObserver* observer_;
  SlamStage stage_;
};

}  // namespace nodlab::slam
