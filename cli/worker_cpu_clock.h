// The CPU time of the SLAM core's mapping worker (the threaded mode), measured on the worker's
// own thread through the core's stage hook: the core reads no clock, and a timer on the caller's
// thread cannot see another thread's work.
//
// Why this and not the process's CPU clock around the calls into the core: the worker maps while
// the caller is out of the core (stepping the simulator, casting rays), so no window on the
// caller's side holds its work; and the process clock over the whole run counts the simulator
// and the sensors too. Only the worker's own thread clock, read where its job begins and ends,
// counts its work and nothing else.
#pragma once

#include <atomic>

#include "cli/cpu_time.h"
#include "slam/stage_observer.h"

namespace nodlab::cli {

// Attach to a Loam in the threaded mode only: in lockstep the mapping runs on the caller's thread,
// whose own timer already counts it.
class WorkerCpuClock : public slam::StageObserver {
 public:
  void Begin(slam::SlamStage stage) override {
    if (stage == slam::SlamStage::kMapping) start_s_ = ThreadCpuSeconds();
  }
  void End(slam::SlamStage stage) override {
    if (stage != slam::SlamStage::kMapping) return;
    // One writer (the worker); atomic so that the caller may read the total at any time.
    total_s_.store(total_s_.load(std::memory_order_relaxed) + ThreadCpuSeconds() - start_s_,
                   std::memory_order_relaxed);
  }
  // The mapping jobs' CPU time so far [s]; the job in flight counts once it ends.
  double total_s() const { return total_s_.load(std::memory_order_relaxed); }

 private:
  double start_s_ = 0.0;  // the worker's alone
  std::atomic<double> total_s_{0.0};
};

}  // namespace nodlab::cli
