#include "sim/trajectory.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nodlab::sim {
namespace {
constexpr double kTouchdownOvershoot_m = 0.05;
constexpr double kMinLegForTurn_m = 0.05;
}  // namespace

const char* FlightPhaseName(FlightPhase phase) {
  switch (phase) {
    case FlightPhase::kClimb:
      return "climb";
    case FlightPhase::kHover:
      return "hover";
    case FlightPhase::kTurn:
      return "turn";
    case FlightPhase::kCruise:
      return "cruise";
    case FlightPhase::kDescend:
      return "descend";
  }
  return "?";
}

double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

Trajectory::Trajectory(const MissionConfig& mission, const Eigen::Vector3d& rest_position_m,
                       double floor_z_m, double initial_yaw_rad)
    : p_end_m_(rest_position_m), yaw_end_rad_(initial_yaw_rad) {
  route_m_.push_back(rest_position_m);
  const Eigen::Vector3d top(rest_position_m.x(), rest_position_m.y(),
                            floor_z_m + mission.takeoff_height_m);
  AddMove(FlightPhase::kClimb, top, mission.climb_speed_mps, mission.accel_mps2);
  AddHover(mission.settle_s);

  std::vector<Eigen::Vector3d> legs_to = mission.waypoints_m;
  legs_to.push_back(top);
  for (const Eigen::Vector3d& to : legs_to) {
    const Eigen::Vector3d delta = to - p_end_m_;
    if (delta.head<2>().norm() > kMinLegForTurn_m) {
      const double heading = std::atan2(delta.y(), delta.x());
      if (std::abs(WrapAngle(heading - yaw_end_rad_)) > 1e-3) {
        AddTurn(heading, mission.turn_rate_radps, mission.turn_accel_radps2);
        AddHover(mission.settle_s);
      }
    }
    AddMove(FlightPhase::kCruise, to, mission.speed_mps, mission.accel_mps2);
    AddHover(mission.settle_s);
  }
  const Eigen::Vector3d touchdown =
      rest_position_m - Eigen::Vector3d(0.0, 0.0, kTouchdownOvershoot_m);
  AddMove(FlightPhase::kDescend, touchdown, mission.land_speed_mps, mission.accel_mps2);
  // The route ends where the vehicle comes to rest; the overshoot below it is only a reference.
  route_m_.back() = rest_position_m;
}

void Trajectory::AddMove(FlightPhase phase, const Eigen::Vector3d& to_m, double rate,
                         double accel) {
  TrapezoidProfile profile((to_m - p_end_m_).norm(), rate, accel);
  segments_.push_back({phase, duration_s_, profile.duration_s(), p_end_m_, to_m, yaw_end_rad_,
                       yaw_end_rad_, profile});
  duration_s_ += profile.duration_s();
  p_end_m_ = to_m;
  route_m_.push_back(to_m);
}

void Trajectory::AddTurn(double to_yaw_rad, double rate, double accel) {
  const double delta = WrapAngle(to_yaw_rad - yaw_end_rad_);
  TrapezoidProfile profile(std::abs(delta), rate, accel);
  const double yaw1 = yaw_end_rad_ + delta;
  segments_.push_back({FlightPhase::kTurn, duration_s_, profile.duration_s(), p_end_m_, p_end_m_,
                       yaw_end_rad_, yaw1, profile});
  duration_s_ += profile.duration_s();
  yaw_end_rad_ = WrapAngle(yaw1);
}

void Trajectory::AddHover(double duration_s) {
  if (duration_s <= 0.0) return;
  segments_.push_back({FlightPhase::kHover, duration_s_, duration_s, p_end_m_, p_end_m_,
                       yaw_end_rad_, yaw_end_rad_, TrapezoidProfile(0.0, 1.0, 1.0)});
  duration_s_ += duration_s;
}

Reference Trajectory::SampleSegment(const Segment& seg, double t_s) const {
  const ProfileSample ps = seg.profile.Sample(t_s - seg.t0_s);
  Reference ref;
  ref.phase = seg.phase;
  const Eigen::Vector3d delta = seg.p1_m - seg.p0_m;
  const double length = delta.norm();
  if (length > 0.0) {
    const Eigen::Vector3d dir = delta / length;
    ref.p_m = seg.p0_m + ps.s * dir;
    ref.v_mps = ps.v * dir;
    ref.a_mps2 = ps.a * dir;
  } else {
    ref.p_m = seg.p0_m;
  }
  const double turn = seg.yaw1_rad - seg.yaw0_rad;
  if (turn != 0.0) {
    const double sign = turn > 0.0 ? 1.0 : -1.0;
    ref.yaw_rad = WrapAngle(seg.yaw0_rad + sign * ps.s);
    ref.yaw_rate_radps = sign * ps.v;
  } else {
    ref.yaw_rad = seg.yaw0_rad;
  }
  return ref;
}

Reference Trajectory::Sample(double t_s) const {
  assert(!segments_.empty());
  // Segments are contiguous in time: find the one whose span holds t_s.
  const auto after = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                                      [](double t, const Segment& seg) {
                                        return t < seg.t0_s + seg.duration_s;
                                      });
  if (after != segments_.end()) return SampleSegment(*after, t_s);
  Reference end = SampleSegment(segments_.back(), t_s);
  end.v_mps.setZero();
  end.a_mps2.setZero();
  end.yaw_rate_radps = 0.0;
  return end;
}

double Trajectory::route_length_m() const {
  double length = 0.0;
  for (size_t i = 1; i < route_m_.size(); ++i) length += (route_m_[i] - route_m_[i - 1]).norm();
  return length;
}

}  // namespace nodlab::sim
