#include "sim/flight_controller.h"

#include <algorithm>
#include <cmath>

namespace nodlab::sim {
namespace {

Eigen::Vector3d Vee(const Eigen::Matrix3d& skew) {
  return Eigen::Vector3d(skew(2, 1), skew(0, 2), skew(1, 0));
}

// Bounds the integrator so a long stall on the ground cannot wind it up.
constexpr double kMaxIntegral_ms = 0.5;

}  // namespace

FlightController::FlightController(const ControllerConfig& config, const RigidBodyParams& body)
    : config_(config), body_(body) {}

Eigen::Vector3d FlightController::DesiredAcceleration(const Reference& ref,
                                                      const VehicleState& state, double dt_s) {
  const double wn = config_.position_bandwidth_radps;
  const double kp = wn * wn;
  const double kd = 2.0 * config_.position_damping * wn;
  const Eigen::Vector3d e_p = state.p_world_m - ref.p_m;
  const Eigen::Vector3d e_v = state.v_world_mps - ref.v_mps;
  position_error_integral_ += e_p * dt_s;
  position_error_integral_ =
      position_error_integral_.cwiseMax(-kMaxIntegral_ms).cwiseMin(kMaxIntegral_ms);

  Eigen::Vector3d acc =
      -kp * e_p - kd * e_v - config_.position_integral_gain * position_error_integral_ + ref.a_mps2;
  acc.z() += body_.gravity_mps2;
  // Keep some upward thrust and bound the tilt: altitude has priority over horizontal tracking.
  acc.z() = std::max(acc.z(), 0.3 * body_.gravity_mps2);
  const double max_horizontal = acc.z() * std::tan(config_.max_tilt_rad);
  const double horizontal = acc.head<2>().norm();
  if (horizontal > max_horizontal) acc.head<2>() *= max_horizontal / horizontal;
  return acc;
}

Wrench FlightController::Update(const Reference& ref, const VehicleState& state, double dt_s) {
  const Eigen::Vector3d acc = DesiredAcceleration(ref, state, dt_s);
  const Eigen::Matrix3d R = state.q_world_body.toRotationMatrix();

  // Desired attitude: body z along the thrust vector, body x as close to the reference yaw as
  // the tilt allows.
  const Eigen::Vector3d b3 = acc.normalized();
  const Eigen::Vector3d heading(std::cos(ref.yaw_rad), std::sin(ref.yaw_rad), 0.0);
  const Eigen::Vector3d b2 = b3.cross(heading).normalized();
  Eigen::Matrix3d R_des;
  R_des.col(0) = b2.cross(b3);
  R_des.col(1) = b2;
  R_des.col(2) = b3;

  const Eigen::Vector3d e_R = 0.5 * Vee(R_des.transpose() * R - R.transpose() * R_des);
  const Eigen::Vector3d w_des_body =
      R.transpose() * R_des * Eigen::Vector3d(0.0, 0.0, ref.yaw_rate_radps);
  const Eigen::Vector3d e_w = state.w_body_radps - w_des_body;

  const double wn = config_.attitude_bandwidth_radps;
  const Eigen::Vector3d angular_acc = -wn * wn * e_R - 2.0 * config_.attitude_damping * wn * e_w;
  Wrench wrench;
  wrench.thrust_n = body_.mass_kg * acc.dot(R.col(2));
  wrench.torque_body_nm = body_.inertia_kgm2 * angular_acc +
                          state.w_body_radps.cross(body_.inertia_kgm2 * state.w_body_radps);
  return wrench;
}

}  // namespace nodlab::sim
