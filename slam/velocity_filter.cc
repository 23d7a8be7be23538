#include "slam/velocity_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace nodlab::slam {

namespace {

const VelocityFilterConfig& Checked(const VelocityFilterConfig& c) {
  const auto require = [](bool ok, const char* field, const char* rule) {
    if (!ok) {
      throw std::invalid_argument(std::string("VelocityFilterConfig::") + field + " must be " +
                                  rule);
    }
  };
  require(c.bias_sigma_mps2 > 0.0, "bias_sigma_mps2", "> 0");
  require(c.bias_random_walk_mps2_per_rts >= 0.0, "bias_random_walk_mps2_per_rts", ">= 0");
  require(c.leak_sigma_mps2 > 0.0, "leak_sigma_mps2", "> 0");
  require(c.leak_correlation_s > 0.0, "leak_correlation_s", "> 0");
  require(c.accel_noise_mps2_per_rthz > 0.0, "accel_noise_mps2_per_rthz", "> 0");
  require(c.initial_velocity_sigma_mps > 0.0, "initial_velocity_sigma_mps", "> 0");
  require(c.position_sigma_m > 0.0, "position_sigma_m", "> 0");
  require(c.innovation_gate_sigma >= 0.0, "innovation_gate_sigma", ">= 0");
  require(c.min_weak_information > 0.0, "min_weak_information", "> 0");
  require(c.min_information >= c.min_weak_information, "min_information",
          ">= min_weak_information");
  return c;
}

// The leak acts on body x and y only.
Eigen::Matrix<double, 3, 2> LeakAxes() {
  Eigen::Matrix<double, 3, 2> S = Eigen::Matrix<double, 3, 2>::Zero();
  S(0, 0) = S(1, 1) = 1.0;
  return S;
}

}  // namespace

VelocityFilter::VelocityFilter(const VelocityFilterConfig& config, const Eigen::Vector3d& p_world_m)
    : config_(Checked(config)) {
  state_.segment<3>(kP) = p_world_m;
  covariance_.block<3, 3>(kV, kV).diagonal().setConstant(config_.initial_velocity_sigma_mps *
                                                         config_.initial_velocity_sigma_mps);
  if (config_.estimate_bias) {
    covariance_.block<3, 3>(kB, kB).diagonal().setConstant(config_.bias_sigma_mps2 *
                                                           config_.bias_sigma_mps2);
  }
  covariance_.block<2, 2>(kL, kL).diagonal().setConstant(config_.leak_sigma_mps2 *
                                                         config_.leak_sigma_mps2);
}

Eigen::Vector3d VelocityFilter::accel_error_mps2() const {
  return state_.segment<3>(kB) + LeakAxes() * state_.segment<2>(kL);
}

void VelocityFilter::Predict(double duration_s, const Eigen::Matrix3d& R_world_start,
                             const ImuSweep& imu) {
  const double T = duration_s;
  const Eigen::Vector3d e = accel_error_mps2();
  const Eigen::Matrix3d RB = R_world_start * imu.displacement_per_bias;
  const Eigen::Matrix3d RC = R_world_start * imu.velocity_change_per_bias;
  const double decay = std::exp(-T / config_.leak_correlation_s);
  state_.segment<3>(kP) += T * state_.segment<3>(kV) + R_world_start * imu.DisplacementWithout(e);
  state_.segment<3>(kV) += R_world_start * imu.VelocityChangeWithout(e);
  state_.segment<2>(kL) *= decay;

  Matrix F = Matrix::Identity();
  F.block<3, 3>(kP, kV) = T * Eigen::Matrix3d::Identity();
  F.block<3, 3>(kP, kB) = -RB;
  F.block<3, 2>(kP, kL) = -RB * LeakAxes();
  F.block<3, 3>(kV, kB) = -RC;
  F.block<3, 2>(kV, kL) = -RC * LeakAxes();
  F.block<2, 2>(kL, kL) *= decay;

  // White acceleration noise q over the sweep, in the world frame.
  const double q = config_.accel_noise_mps2_per_rthz * config_.accel_noise_mps2_per_rthz;
  Matrix Q = Matrix::Zero();
  Q.block<3, 3>(kP, kP).diagonal().setConstant(q * T * T * T / 3.0);
  Q.block<3, 3>(kP, kV).diagonal().setConstant(q * T * T / 2.0);
  Q.block<3, 3>(kV, kP).diagonal().setConstant(q * T * T / 2.0);
  Q.block<3, 3>(kV, kV).diagonal().setConstant(q * T);
  if (config_.estimate_bias) {
    Q.block<3, 3>(kB, kB).diagonal().setConstant(config_.bias_random_walk_mps2_per_rts *
                                                 config_.bias_random_walk_mps2_per_rts * T);
  }
  Q.block<2, 2>(kL, kL).diagonal().setConstant(config_.leak_sigma_mps2 * config_.leak_sigma_mps2 *
                                               (1.0 - decay * decay));
  covariance_ = F * covariance_ * F.transpose() + Q;
}

// One scalar measurement z = u . p with sigma sigma_m; false if the gate refused it.
bool VelocityFilter::UpdateAlong(const Eigen::Vector3d& u_world, double z_m, double sigma_m) {
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H.segment<3>(kP) = u_world.transpose();
  const double r = sigma_m * sigma_m;
  const double s = (H * covariance_ * H.transpose()).value() + r;
  const double innovation = z_m - (H * state_).value();
  if (config_.innovation_gate_sigma > 0.0 &&
      std::abs(innovation) > config_.innovation_gate_sigma * std::sqrt(s)) {
    return false;
  }
  const Vector K = covariance_ * H.transpose() / s;
  state_ += K * innovation;
  // Joseph form: stays symmetric and positive whatever the rounding.
  const Matrix A = Matrix::Identity() - K * H;
  covariance_ = A * covariance_ * A.transpose() + r * K * K.transpose();
  return true;
}

int VelocityFilter::Update(const Eigen::Vector3d& p_world_end_m,
                           const Eigen::Matrix3d& R_world_start,
                           const Eigen::Matrix3d& translation_information) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(translation_information);
  int used = 0;
  for (int k = 0; k < 3; ++k) {
    const double information =
        std::clamp(eig.eigenvalues()[k], config_.min_weak_information, config_.min_information);
    const Eigen::Vector3d u = R_world_start * eig.eigenvectors().col(k);
    const double z = u.dot(p_world_end_m);
    // Orthogonal directions with independent scatter: one at a time is the batch update.
    if (UpdateAlong(u, z,
                    config_.position_sigma_m * std::sqrt(config_.min_information / information))) {
      ++used;
    } else {
      // Refused: the position follows the map's there, which is where the next sweep starts.
      state_.segment<3>(kP) += u * (z - u.dot(state_.segment<3>(kP)));
    }
  }
  return used;
}

void VelocityFilter::Restart(const Eigen::Vector3d& p_world_m, const Eigen::Vector3d& v_world_mps) {
  state_.segment<3>(kP) = p_world_m;
  state_.segment<3>(kV) = v_world_mps;
  covariance_.block<6, kN>(kP, 0).setZero();
  covariance_.block<kN, 6>(0, kP).setZero();
  covariance_.block<3, 3>(kV, kV).diagonal().setConstant(config_.initial_velocity_sigma_mps *
                                                         config_.initial_velocity_sigma_mps);
}

}  // namespace nodlab::slam
