// The calling thread's CPU time, the clock every benchmark reads: it counts only this thread's
// work, so a shared, noisy machine disturbs it less than wall time.
#pragma once

#include <time.h>

namespace nodlab::cli {

inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace nodlab::cli
