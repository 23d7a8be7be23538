// The threaded real-time mode's mapping thread: one thread for the whole flight, which maps one
// sweep at a time while the odometry goes on with the next (LOAM's two processes). A thread per
// sweep, as std::async gave, costs a thread creation twice a second for nothing, and leaves the
// thread that maps anonymous to tools (`top -H`, a profiler): this one is named `slam-mapping`.
//
// At most one job is in flight: Start hands one over, Take or TakeIfDone give it back mapped.
// Nothing here reads a clock; the caller's StageObserver, if any, is told of each job's
// kMapping stage on the worker's own thread, which is how a caller times the worker.
#pragma once

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "slam/lidar_mapping.h"
#include "slam/mapping_job.h"
#include "slam/stage_observer.h"

namespace nodlab::slam {

class MappingWorker {
 public:
  // Maps into `mapping`, which must outlive the worker and be left alone while a job is in
  // flight. Starts the thread.
  explicit MappingWorker(LidarMapping& mapping);
  // Lets the job in flight, if any, finish (the map stays whole; the result is dropped), then
  // ends the thread.
  ~MappingWorker();
  MappingWorker(const MappingWorker&) = delete;
  MappingWorker& operator=(const MappingWorker&) = delete;

  // Hands over a sweep to map; no job may be in flight. The observer (null for none) is told of
  // the job's kMapping stage, from the worker's thread.
  void Start(MappingJob job, StageObserver* observer);
  // A job was started and not taken back yet.
  bool in_flight() const;
  // The job in flight once it is mapped; nothing while it is not (or none is in flight).
  std::optional<MappingJob> TakeIfDone();
  // Waits for the job in flight and gives it back mapped; one must be in flight. Rethrows what
  // the mapping threw.
  MappingJob Take();

 private:
  void Run();
  MappingJob Hand(std::unique_lock<std::mutex>& lock);

  LidarMapping& mapping_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  // Guarded by mutex_; the job itself is the worker's alone between Start and done_.
  std::optional<MappingJob> job_;
  StageObserver* observer_ = nullptr;
  bool done_ = false;
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::thread thread_;  // last: it starts once the rest exists
};

}  // namespace nodlab::slam
