#include "metrics/tum_trajectory.h"

#include <stdexcept>

namespace nodlab::metrics {

TumWriter::TumWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error(path + ": cannot create file");
}

TumWriter::~TumWriter() {
  if (file_) std::fclose(file_);
}

void TumWriter::Write(double t_s, const Eigen::Vector3d& p_m, const Eigen::Quaterniond& q) {
  // Fixed precision: 1 us and 1 um, far below any error nodlab measures, and identical bytes for
  // identical runs.
  std::fprintf(file_, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", t_s, p_m.x(), p_m.y(), p_m.z(),
               q.x(), q.y(), q.z(), q.w());
}

void TumWriter::Close() {
  if (!file_) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace nodlab::metrics
