#include "slam/heading_scale_estimator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "slam/config_rule.h"

namespace nodlab::slam {
namespace {

const HeadingScaleConfig& Checked(const HeadingScaleConfig& c) {
  const auto require = [](bool ok, const char* field, const char* rule) {
    RequireField(ok, "HeadingScaleConfig", field, rule);
  };
  require(c.initial_sigma > 0.0, "initial_sigma", "> 0");
  require(c.random_walk_per_rts >= 0.0, "random_walk_per_rts", ">= 0");
  require(c.innovation_sigma_rad > 0.0, "innovation_sigma_rad", "> 0");
  require(c.innovation_gate_sigma >= 0.0, "innovation_gate_sigma", ">= 0");
  require(c.unmodelled_per_turn >= 0.0, "unmodelled_per_turn", ">= 0");
  return c;
}

}  // namespace

double TurnAboutWorldZ(const Eigen::Quaterniond& q_world) {
  const Eigen::AngleAxisd turn(q_world.normalized());
  return turn.angle() * turn.axis().z();
}

HeadingScaleEstimator::HeadingScaleEstimator(const HeadingScaleConfig& config)
    : config_(Checked(config)), variance_(config.initial_sigma * config.initial_sigma) {}

Eigen::Quaterniond HeadingScaleEstimator::Correct(const Eigen::Quaterniond& q_world_body) {
  if (!config_.enabled) return q_world_body;
  if (started_) {
    correction_rad_ -=
        scale_error_ * TurnAboutWorldZ(q_world_body * previous_q_world_body_.conjugate());
  }
  started_ = true;
  previous_q_world_body_ = q_world_body;
  return Eigen::AngleAxisd(correction_rad_, Eigen::Vector3d::UnitZ()) * q_world_body;
}

bool HeadingScaleEstimator::Update(double duration_s, double imu_turn_rad, double map_turn_rad,
                                   double map_sigma_rad) {
  if (!config_.enabled) return false;
  const double walk = config_.random_walk_per_rts;
  variance_ += walk * walk * duration_s;
  const double h = map_turn_rad;
  const double y = imu_turn_rad - map_turn_rad;
  const double r = std::pow(config_.innovation_sigma_rad, 2) + std::pow(map_sigma_rad, 2);
  const double s = h * h * variance_ + r;
  const double gate = config_.innovation_gate_sigma;
  if (gate > 0.0 && y * y > gate * gate * s) return false;
  const double gain = variance_ * h / s;
  scale_error_ += gain * y;
  variance_ *= 1.0 - gain * h;
  return true;
}

}  // namespace nodlab::slam
