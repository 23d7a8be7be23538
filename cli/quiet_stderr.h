// Holds file descriptor 2 on /dev/null while it lives. OctoMap reports its progress on stderr
// (C stdio) when it reads or writes a tree, and a run's stderr carries our one-line errors.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>

namespace nodlab::cli {

class QuietStderr {
 public:
  QuietStderr() : saved_(dup(STDERR_FILENO)), null_(open("/dev/null", O_WRONLY)) {
    std::fflush(stderr);
    if (saved_ >= 0 && null_ >= 0) dup2(null_, STDERR_FILENO);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      dup2(saved_, STDERR_FILENO);
      close(saved_);
    }
    if (null_ >= 0) close(null_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_;
  int null_;
};

}  // namespace nodlab::cli
