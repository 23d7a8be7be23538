// Control allocation: turns a thrust and body torque into the four rotor thrusts, within each
// rotor's thrust range. When the rotors cannot deliver all of it, yaw torque gives way first,
// then everything is clipped, so attitude keeps priority over heading.
#pragma once

#include <array>

#include <Eigen/Core>

#include "sim/flight_controller.h"

namespace nodlab::sim {

struct RotorGeometry {
  Eigen::Vector2d xy_from_com_m;  // rotor hub relative to the centre of mass, body axes
  double yaw_torque_per_n_m;      // reaction torque about body +z per newton of thrust
};

class RotorMixer {
 public:
  RotorMixer(const std::array<RotorGeometry, 4>& rotors, double max_thrust_n);

  std::array<double, 4> Allocate(const Wrench& wrench) const;

 private:
  Eigen::Matrix4d wrench_from_thrust_inverse_;
  double max_thrust_n_;
};

}  // namespace nodlab::sim
