#include "slam/accel_bias_estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "slam/config_rule.h"

namespace nodlab::slam {

namespace {

const AccelBiasConfig& Checked(const AccelBiasConfig& c) {
  const auto require = [](bool ok, const char* field, const char* rule) {
    RequireField(ok, "AccelBiasConfig", field, rule);
  };
  require(c.initial_sigma_mps2 > 0.0, "initial_sigma_mps2", "> 0");
  require(c.random_walk_mps2_per_rts >= 0.0, "random_walk_mps2_per_rts", ">= 0");
  require(c.innovation_sigma_m > 0.0, "innovation_sigma_m", "> 0");
  require(c.innovation_gate_sigma >= 0.0, "innovation_gate_sigma", ">= 0");
  require(c.min_information >= 0.0, "min_information", ">= 0");
  return c;
}

}  // namespace

AccelBiasEstimator::AccelBiasEstimator(const AccelBiasConfig& config)
    : config_(Checked(config)),
      covariance_(Eigen::Matrix3d::Identity() * config.initial_sigma_mps2 *
                  config.initial_sigma_mps2) {}

// Keeps the directions (rows of U) whose innovation lies within innovation_gate_sigma of what
// the filter expects from its own doubt and the innovation's variance r.
int AccelBiasEstimator::KeepConsistent(const Eigen::Vector3d& innovation_m,
                                       const Eigen::Matrix3d& innovation_per_bias, double r,
                                       Eigen::Matrix<double, Eigen::Dynamic, 3>* U,
                                       int used) const {
  if (config_.innovation_gate_sigma <= 0.0) return used;
  int kept = 0;
  for (int k = 0; k < used; ++k) {
    const Eigen::RowVector3d u = U->row(k);
    const Eigen::RowVector3d h = u * innovation_per_bias;
    const double expected = std::sqrt((h * covariance_ * h.transpose()).value() + r);
    if (std::abs(u.dot(innovation_m)) <= config_.innovation_gate_sigma * expected) {
      U->row(kept++) = u;
    }
  }
  return kept;
}

int AccelBiasEstimator::Update(double duration_s, const Eigen::Vector3d& innovation_m,
                               const Eigen::Matrix3d& innovation_per_bias,
                               const Eigen::Matrix3d& translation_information) {
  if (!config_.enabled || duration_s <= 0.0) return 0;
  covariance_.diagonal().array() +=
      config_.random_walk_mps2_per_rts * config_.random_walk_mps2_per_rts * duration_s;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(translation_information);
  // Rows of U: the well-constrained directions; the measurement is U y = U M (b - b^) + n.
  Eigen::Matrix<double, Eigen::Dynamic, 3> U(3, 3);
  int used = 0;
  for (int k = 0; k < 3; ++k) {
    if (eig.eigenvalues()[k] >= config_.min_information) {
      U.row(used++) = eig.eigenvectors().col(k).transpose();
    }
  }
  const double r = config_.innovation_sigma_m * config_.innovation_sigma_m;
  used = KeepConsistent(innovation_m, innovation_per_bias, r, &U, used);
  if (used == 0) return 0;
  const Eigen::MatrixXd H = U.topRows(used) * innovation_per_bias;
  const Eigen::VectorXd z = U.topRows(used) * innovation_m;
  const Eigen::MatrixXd S =
      H * covariance_ * H.transpose() + r * Eigen::MatrixXd::Identity(used, used);
  const Eigen::MatrixXd K =
      covariance_ * H.transpose() * S.ldlt().solve(Eigen::MatrixXd::Identity(used, used));
  bias_mps2_ += K * z;
  // Joseph form: stays symmetric and positive whatever the rounding.
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - K * H;
  covariance_ = A * covariance_ * A.transpose() + r * K * K.transpose();
  return used;
}

}  // namespace nodlab::slam
