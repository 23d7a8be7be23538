#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace nodlab::io {
namespace {

std::runtime_error WriteFailed(const std::string& path, int error) {
  return std::runtime_error(path + ": write failed: " + std::strerror(error));
}

// Makes the finished temporary file readable like the run's other files (mkstemp creates it
// private, 0600), flushes it and renames it to path. Returns errno, 0 on success.
int Commit(const std::string& temporary, const std::string& path) {
  const int fd = open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  const bool ok = fchmod(fd, 0644) == 0 && fsync(fd) == 0;
  const int saved_errno = errno;
  if (close(fd) != 0 && ok) return errno;
  if (!ok) return saved_errno;
  return std::rename(temporary.c_str(), path.c_str()) == 0 ? 0 : errno;
}

void WriteText(const std::string& path, const std::string& temporary, const std::string& text) {
  const int fd = open(temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw WriteFailed(path, errno);
  size_t written = 0;
  int error = 0;
  while (written < text.size() && error == 0) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error = errno;
    if (n == 0) error = EIO;
    if (n > 0) written += static_cast<size_t>(n);
  }
  if (close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw WriteFailed(path, error);
}

}  // namespace

void WriteFileAtomically(const std::string& path, const std::string& text) {
  WriteFileAtomically(path,
                      [&](const std::string& temporary) { WriteText(path, temporary, text); });
}

void WriteFileAtomically(
    const std::string& path,
    const std::function<void(const std::string& temporary_path)>& write_whole_file) {
  std::string temporary = path + ".tmp-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  close(fd);
  try {
    write_whole_file(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  if (const int error = Commit(temporary, path); error != 0) {
    std::remove(temporary.c_str());
    throw WriteFailed(path, error);
  }
}

}  // namespace nodlab::io
