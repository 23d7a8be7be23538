#include "metrics/flight_figures.h"

#include <algorithm>
#include <cmath>

namespace nodlab::metrics {

FlightFigures MeasureFlight(const Trajectory& ground_truth) {
  const std::vector<StampedPose>& poses = ground_truth.poses;
  FlightFigures figures;
  for (size_t k = 1; k < poses.size(); ++k) {
    const StampedPose& a = poses[k - 1];
    const StampedPose& b = poses[k];
    const double dt_s = b.t_s - a.t_s;
    figures.max_speed_mps =
        std::max(figures.max_speed_mps, (b.p_world_m - a.p_world_m).head<2>().norm() / dt_s);
    // The rotation from a to b in world axes, R_b R_a^T, as a rotation vector over dt.
    const Eigen::AngleAxisd turn(b.q_world_body * a.q_world_body.conjugate());
    const double yaw_rate_radps = turn.angle() * turn.axis().z() / dt_s;
    figures.max_turn_rate_radps = std::max(figures.max_turn_rate_radps, std::abs(yaw_rate_radps));
  }
  return figures;
}

}  // namespace nodlab::metrics
