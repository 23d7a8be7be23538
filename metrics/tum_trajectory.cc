#include "metrics/tum_trajectory.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "metrics/trajectory_error.h"

namespace nodlab::metrics {
namespace {

constexpr int kTumFields = 8;
constexpr const char* kFieldNames[kTumFields] = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};

bool IsBlankOrComment(const std::string& line) {
  const size_t first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

// One data line into its eight numbers; the message says what is wrong, empty when nothing is.
std::string ParseFields(const std::string& line, double (&v)[kTumFields]) {
  std::istringstream stream(line);
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  if (words.size() != kTumFields) {
    return "expected 8 numbers (t x y z qx qy qz qw), found " + std::to_string(words.size());
  }
  for (int i = 0; i < kTumFields; ++i) {
    const std::string& word = words[i];
    char* end = nullptr;
    v[i] = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') {
      return std::string(kFieldNames[i]) + ": '" + word + "' is not a number";
    }
    if (!std::isfinite(v[i])) return std::string(kFieldNames[i]) + ": '" + word + "' is not finite";
  }
  return "";
}

}  // namespace

Trajectory ReadTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TrajectoryError(path + ": cannot open (" + std::strerror(errno) + ")");
  Trajectory trajectory;
  trajectory.source = path;
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (IsBlankOrComment(line)) continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    double v[kTumFields];
    const std::string wrong = ParseFields(line, v);
    if (!wrong.empty()) throw TrajectoryError(where + wrong);
    StampedPose pose;
    pose.t_s = v[0];
    if (!trajectory.poses.empty() && pose.t_s <= trajectory.poses.back().t_s) {
      std::ostringstream msg;
      msg.precision(17);
      msg << where << "time " << pose.t_s << " s is not after the previous pose's "
          << trajectory.poses.back().t_s << " s";
      throw TrajectoryError(msg.str());
    }
    pose.p_world_m = Eigen::Vector3d(v[1], v[2], v[3]);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-9) throw TrajectoryError(where + "the quaternion is zero");
    pose.q_world_body = q.normalized();
    trajectory.poses.push_back(pose);
  }
  if (in.bad()) throw TrajectoryError(path + ": read failed");
  if (trajectory.poses.empty()) throw TrajectoryError(path + ": no poses");
  return trajectory;
}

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
