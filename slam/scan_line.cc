#include "slam/scan_line.h"

#include <cassert>
#include <cmath>

#include "slam/so3.h"

namespace nodlab::slam {

BeamDirections::BeamDirections() {
  unit_.reserve(sensors::Utm30lx::kStepsPerRevolution);
  for (int i = 0; i < sensors::Utm30lx::kStepsPerRevolution; ++i) {
    const double a = sensors::Utm30lx::StepAngleRad(i);
    unit_.emplace_back(std::cos(a), std::sin(a));
  }
}

const Eigen::Vector2d& BeamDirections::operator[](int step) const {
  assert(step >= 0 && step < static_cast<int>(unit_.size()));
  return unit_[step];
}

std::optional<ScanLine> AssembleScanLine(const sensors::LidarScan& scan, const ServoTrack& servo,
                                         const sensors::LidarMount& mount,
                                         const BeamDirections& beams,
                                         const AssemblyConfig& config) {
  const int steps = scan.step_count();
  if (steps == 0 || !servo.Covers(scan.StepTime(0)) || !servo.Covers(scan.StepTime(steps - 1))) {
    return std::nullopt;
  }
  ScanLine line;
  line.t_s = scan.t_s;
  line.origin_body = mount.BodyFromLidar(servo.AngleAt(scan.StepTime(steps / 2))).translation();
  line.points.reserve(steps);
  std::vector<double> angles_rad;
  servo.AnglesAt(scan.t_s, scan.step_period_s, steps, &angles_rad);
  for (int i = 0; i < steps; ++i) {
    const float r = scan.Range(i);
    if (r <= 0.0f || r < config.min_range_m) continue;
    const Eigen::Vector2d q = static_cast<double>(r) * beams[i];
    double c, s;
    CosSin(angles_rad[i], &c, &s);
    const Eigen::Vector3d p = mount.BodyPoint(c, s, Eigen::Vector3d(q.x(), q.y(), 0));
    const bool on_airframe = (p.array() >= config.self_box_min_m.array()).all() &&
                             (p.array() <= config.self_box_max_m.array()).all();
    if (on_airframe) continue;
    line.points.push_back({p, q, scan.StepTime(i), r, i});
  }
  return line;
}

}  // namespace nodlab::slam
