// A hook that lets a caller time the SLAM core's stages without the core reading a clock: the
// benchmark's observer reads one, a flight build passes none.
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
