// Helpers for the IMU model's tests: a configuration with every error off, the truth at rest, and
// feeding a run of physics steps; the attitude's roll, pitch and heading; a sample's spread.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "sensors/imu_model.h"

namespace nodlab::test::imu {

using sensors::ImuConfig;
using sensors::ImuModel;
using sensors::ImuSample;
using sensors::ImuTruth;

constexpr double kDt_s = 1e-3;
constexpr double kGravity_mps2 = 9.81;

inline ImuConfig Quiet() {
  ImuConfig config;
  config.white_noise = false;
  config.bias = false;
  config.attitude_error = false;
  config.gyro_scale_error = 0.0;
  return config;
}

inline ImuTruth AtRest(double, double) {
  ImuTruth truth;
  truth.specific_force_body_mps2 = Eigen::Vector3d(0.0, 0.0, kGravity_mps2);
  return truth;
}

// Feeds `steps` contiguous physics steps from t = 0; truth_of(start, end) gives each step's truth.
inline std::vector<ImuSample> Run(
    ImuModel& imu, int64_t steps, double dt_s,
    const std::function<ImuTruth(double, double)>& truth_of = AtRest) {
  std::vector<ImuSample> out;
  for (int64_t i = 0; i < steps; ++i) {
    ImuTruth truth = truth_of(i * dt_s, (i + 1) * dt_s);
    truth.t_s = (i + 1) * dt_s;
    truth.dt_s = dt_s;
    if (auto sample = imu.Add(truth)) out.push_back(*sample);
  }
  return out;
}

inline double StdDev(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v / x.size();
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean) / (x.size() - 1);
  return std::sqrt(var);
}

// Roll and pitch that gravity in the estimated body frame implies, and the heading of body x.
inline Eigen::Vector3d RollPitchYaw(const Eigen::Quaterniond& q_world_body) {
  const Eigen::Matrix3d r = q_world_body.toRotationMatrix();
  const Eigen::Vector3d up_body = r.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x_world = r * Eigen::Vector3d::UnitX();
  return {std::atan2(up_body.y(), up_body.z()), -std::asin(up_body.x()),
          std::atan2(x_world.y(), x_world.x())};
}

}  // namespace nodlab::test::imu
