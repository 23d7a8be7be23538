// The velocity carried from one sweep into the next, along directions the map does not see.
// There the mapped motion is the prior's, so the velocity is the IMU's alone, and the IMU's
// errors add up sweep after sweep: the autopilot's 0.2 degree tilt error leaks 0.034 m/s^2 of
// gravity (correlated over 5 s) and the accelerometer keeps a residual bias, so its velocity
// change over a one-second sweep is 0.03-0.06 m/s off, the same way for seconds (measured along
// the held-out long corridor, where 10 s of such sweeps left the estimate metres short). A
// vehicle under position control changes its velocity by nothing while it cruises, and by
// metres a second when it brakes or sets off. So along an unseen direction the IMU's change is
// weighed by how far it stands clear of its own error, w = dv^2 / (dv^2 + sigma^2): a shrinkage
// toward constant velocity (the motion model of KISS-ICP and of LOAM without an IMU) that keeps a
// manoeuvre and drops a drift. Seen directions keep the IMU's whole change.
#pragma once

#include <Eigen/Core>

namespace nodlab::slam {

struct UnseenVelocityConfig {
  // The IMU's velocity-change error along an unseen direction over a sweep [m/s]: w is 1/2 at a
  // change this large. 0 keeps the IMU's whole change everywhere (as before).
  double sigma_mps = 0.1;
  // A direction is unseen below this many matches' worth of constraint (an eigenvalue of
  // MappingReport::translation_information). Along the long corridor's axis a sweep has 2-20; a
  // sweep that sees walls has thousands across them.
  double max_information = 20.0;
};

struct WeighedVelocityChange {
  Eigen::Vector3d dv_mps = Eigen::Vector3d::Zero();
  // d(dv_mps) / d(the IMU's dv): how a change in the IMU's (an accelerometer bias) reaches it.
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Identity();
};

// dv (the IMU's velocity change over a sweep) with its part along each unseen direction of the
// translation information (same frame) weighed by w.
WeighedVelocityChange UnseenVelocityChange(const Eigen::Vector3d& dv_mps,
                                           const Eigen::Matrix3d& translation_information,
                                           const UnseenVelocityConfig& config);

}  // namespace nodlab::slam
