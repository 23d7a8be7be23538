#include "slam/scan_line.h"

#include <cmath>

namespace nodlab::slam {
std::optional<ScanLine> AssembleScanLine(const sensors::LidarScan& scan, const ServoTrack& servo,
                                         const sensors::LidarMount& mount,
                                         const AssemblyConfig& config) {
  const int steps = scan.step_count();
  if (steps == 0 || !servo.Covers(scan.StepTime(0)) || !servo.Covers(scan.StepTime(steps - 1))) {
    return std::nullopt;
  }
  ScanLine line;
  line.t_s = scan.t_s;
  line.origin_body = mount.BodyFromLidar(servo.AngleAt(scan.StepTime(steps / 2))).translation();
  line.points.reserve(steps);
  for (int i = 0; i < steps; ++i) {
    const float r = scan.Range(i);
    if (r <= 0.0f || r < config.min_range_m) continue;
    const double t = scan.StepTime(i);
    const double a = sensors::Utm30lx::StepAngleRad(i);
    const Eigen::Vector3d p =
        mount.BodyPoint(servo.AngleAt(t), Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
    const bool on_airframe = (p.array() >= config.self_box_min_m.array()).all() &&
                             (p.array() <= config.self_box_max_m.array()).all();
    if (on_airframe) continue;
    line.points.push_back({p, t, r, i});
  }
  return line;
}

}  // namespace nodlab::slam
