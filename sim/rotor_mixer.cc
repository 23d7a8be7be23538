#include "sim/rotor_mixer.h"

#include <algorithm>
#include <cassert>

namespace nodlab::sim {

RotorMixer::RotorMixer(const std::array<RotorGeometry, 4>& rotors, double max_thrust_n)
    : max_thrust_n_(max_thrust_n) {
  // Rows: total thrust, roll torque (y * T), pitch torque (-x * T), yaw torque (c * T).
  Eigen::Matrix4d wrench_from_thrust;
  for (int i = 0; i < 4; ++i) {
    wrench_from_thrust(0, i) = 1.0;
    wrench_from_thrust(1, i) = rotors[i].xy_from_com_m.y();
    wrench_from_thrust(2, i) = -rotors[i].xy_from_com_m.x();
    wrench_from_thrust(3, i) = rotors[i].yaw_torque_per_n_m;
  }
  assert(std::abs(wrench_from_thrust.determinant()) > 1e-9);
  wrench_from_thrust_inverse_ = wrench_from_thrust.inverse();
}

std::array<double, 4> RotorMixer::Allocate(const Wrench& wrench) const {
  const Eigen::Vector4d without_yaw =
      wrench_from_thrust_inverse_ *
      Eigen::Vector4d(wrench.thrust_n, wrench.torque_body_nm.x(), wrench.torque_body_nm.y(), 0.0);
  const Eigen::Vector4d yaw_only = wrench_from_thrust_inverse_.col(3) * wrench.torque_body_nm.z();
  // Largest share of the yaw torque that keeps every rotor within [0, max].
  double yaw_share = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double t = without_yaw(i) + yaw_only(i);
    if (yaw_only(i) > 0.0 && t > max_thrust_n_) {
      yaw_share =
          std::min(yaw_share, std::max(0.0, (max_thrust_n_ - without_yaw(i)) / yaw_only(i)));
    } else if (yaw_only(i) < 0.0 && t < 0.0) {
      yaw_share = std::min(yaw_share, std::max(0.0, -without_yaw(i) / yaw_only(i)));
    }
  }
  std::array<double, 4> thrust{};
  for (int i = 0; i < 4; ++i) {
    thrust[i] = std::clamp(without_yaw(i) + yaw_share * yaw_only(i), 0.0, max_thrust_n_);
  }
  return thrust;
}

}  // namespace nodlab::sim
