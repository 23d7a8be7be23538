// The reference the flight controller tracks: climb, then for each leg an in-place turn to face it
// and a straight flight along it, then the return to the take-off spot and the descent.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/mission.h"
#include "sim/trapezoid_profile.h"

namespace nodlab::sim {

enum class FlightPhase { kClimb, kHover, kTurn, kCruise, kDescend };

const char* FlightPhaseName(FlightPhase phase);

// Desired state of the body origin, world frame.
struct Reference {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  FlightPhase phase = FlightPhase::kHover;
};

class Trajectory {
 public:
  // rest_position_m: the body origin resting on the floor at the take-off spot; the floor is at
  // floor_z_m there. The final descent aims touchdown_overshoot_m below the resting height so the
  // legs are pressed onto the floor and the touchdown is detected by contact.
  Trajectory(const MissionConfig& mission, const Eigen::Vector3d& rest_position_m, double floor_z_m,
             double initial_yaw_rad);

  Reference Sample(double t_s) const;
  double duration_s() const { return duration_s_; }
  // The polyline flown, from the resting position through every waypoint back down to it.
  const std::vector<Eigen::Vector3d>& route_m() const { return route_m_; }
  double route_length_m() const;

 private:
  struct Segment {
    FlightPhase phase;
    double t0_s;
    double duration_s;
    Eigen::Vector3d p0_m, p1_m;
    double yaw0_rad, yaw1_rad;
    TrapezoidProfile profile;
  };

  void AddMove(FlightPhase phase, const Eigen::Vector3d& to_m, double rate, double accel);
  void AddTurn(double to_yaw_rad, double rate, double accel);
  void AddHover(double duration_s);
  Reference SampleSegment(const Segment& seg, double t_s) const;

  std::vector<Segment> segments_;
  std::vector<Eigen::Vector3d> route_m_;
  Eigen::Vector3d p_end_m_;
  double yaw_end_rad_;
  double duration_s_ = 0.0;
};

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

}  // namespace nodlab::sim
