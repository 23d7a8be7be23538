// The process's resident-set high-water mark, the memory figure every report reads.
#pragma once

#include <sys/resource.h>

namespace nodlab::cli {

// Peak resident set so far [MB], from the kernel's own account (ru_maxrss is in KiB on Linux).
inline double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace nodlab::cli
