#include "slam/mapping_worker.h"

#include <pthread.h>

#include <cassert>
#include <utility>

namespace nodlab::slam {

MappingWorker::MappingWorker(LidarMapping& mapping)
    : mapping_(mapping), thread_([this] { Run(); }) {}

MappingWorker::~MappingWorker() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void MappingWorker::Start(MappingJob job, StageObserver* observer) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    assert(!job_ && "one job at a time: take the last one first");
    job_ = std::move(job);
    observer_ = observer;
    done_ = false;
  }
  changed_.notify_all();
}

bool MappingWorker::in_flight() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return job_.has_value();
}

std::optional<MappingJob> MappingWorker::TakeIfDone() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!job_ || !done_) return std::nullopt;
  return Hand(lock);
}

MappingJob MappingWorker::Take() {
  std::unique_lock<std::mutex> lock(mutex_);
  assert(job_ && "no job in flight");
  changed_.wait(lock, [this] { return done_; });
  return Hand(lock);
}

MappingJob MappingWorker::Hand(std::unique_lock<std::mutex>& lock) {
  MappingJob job = std::move(*job_);
  job_.reset();
  done_ = false;
  if (std::exception_ptr failure = std::exchange(failure_, nullptr)) {
    lock.unlock();
    std::rethrow_exception(failure);
  }
  return job;
}

void MappingWorker::Run() {
  pthread_setname_np(pthread_self(), "slam-mapping");
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    // A job handed over is mapped even when stopping: the map must not be left half-updated.
    changed_.wait(lock, [this] { return stopping_ || (job_ && !done_); });
    if (!job_ || done_) return;
    MappingJob* job = &*job_;
    StageObserver* observer = observer_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      const StageScope scope(observer, SlamStage::kMapping);
      RunMappingJob(mapping_, job);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    failure_ = failure;
    done_ = true;
    changed_.notify_all();
  }
}

}  // namespace nodlab::slam
