#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

namespace nodlab::sim {
namespace {

constexpr double kRestClearance_m = 0.001;  // spawn just above the floor, then settle onto it

Eigen::Quaterniond YawQuaternion(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

}  // namespace

const char* FlightStatusName(FlightStatus status) {
  switch (status) {
    case FlightStatus::kFlying:
      return "flying";
    case FlightStatus::kLanded:
      return "landed";
    case FlightStatus::kCrashed:
      return "crashed";
    case FlightStatus::kTimedOut:
      return "timed out";
  }
  return "?";
}

Simulation::Simulation(const WorldModel& world, const FlightSetup& setup)
    : setup_(setup),
      model_(mj_copyModel(nullptr, world.model()), mj_deleteModel),
      data_(mj_makeData(model_.get()), mj_deleteData),
      vehicle_(FindVehicle(model_.get())),
      timestep_s_(setup.sim.timestep_s),
      controller_(setup.controller, vehicle_.rigid_body),
      servo_(setup.servo) {
  model_->opt.timestep = timestep_s_;
  mixer_ = std::make_unique<RotorMixer>(vehicle_.rotors, vehicle_.max_rotor_thrust_n);

  // Probe the world with the vehicle parked far below it, so rays see only the world.
  mjData* d = data_.get();
  double* root = d->qpos + vehicle_.root_qpos_adr;
  root[2] = -1e4;
  mj_kinematics(model_.get(), d);
  const MissionConfig& mission = setup.mission;
  spot_ = FindLandingSpot(model_.get(), d, mission.takeoff_xy_m, mission.takeoff_height_m);
  spot_.radius_m = setup.sim.landing_radius_m;
  const Eigen::Vector3d rest(mission.takeoff_xy_m.x(), mission.takeoff_xy_m.y(),
                             spot_.z_m + vehicle_.rest_height_m + kRestClearance_m);
  trajectory_ = std::make_unique<Trajectory>(mission, rest, spot_.z_m, mission.takeoff_yaw_rad);
  CheckRoute(model_.get(), d, trajectory_->route_m(), spot_, setup.envelope);

  const Eigen::Quaterniond q = YawQuaternion(mission.takeoff_yaw_rad);
  root[0] = rest.x();
  root[1] = rest.y();
  root[2] = rest.z();
  root[3] = q.w();
  root[4] = q.x();
  root[5] = q.y();
  root[6] = q.z();
  mj_forward(model_.get(), d);
  culler_ = std::make_unique<ContactCuller>(model_.get(), d, vehicle_);
  monitor_ = std::make_unique<CollisionMonitor>(model_.get(), vehicle_, spot_);
  last_position_m_ = rest;
  state_ = ReadState();
}

BodyPose Simulation::body_pose() const {
  const double* root = data_->qpos + vehicle_.root_qpos_adr;
  return {Eigen::Vector3d(root[0], root[1], root[2]),
          Eigen::Quaterniond(root[3], root[4], root[5], root[6])};
}

VehicleState Simulation::ReadState() const {
  const BodyPose pose = body_pose();
  const double* vel = data_->qvel + vehicle_.root_qvel_adr;
  VehicleState state;
  state.p_world_m = pose.p_world_m;
  state.q_world_body = pose.q_world_body.normalized();
  state.v_world_mps = Eigen::Vector3d(vel[0], vel[1], vel[2]);
  state.w_body_radps = Eigen::Vector3d(vel[3], vel[4], vel[5]);
  return state;
}

void Simulation::ApplyControls(const Reference& ref, const VehicleState& state) {
  mjData* d = data_.get();
  const Wrench wrench = controller_.Update(ref, state, timestep_s_);
  const std::array<double, 4> thrust = mixer_->Allocate(wrench);
  for (int i = 0; i < 4; ++i) {
    d->ctrl[vehicle_.rotor_actuator_ids[i]] = touchdown_step_ ? 0.0 : thrust[i];
  }
  const double goal = NodGoal(setup_.nod, time_s());
  d->ctrl[vehicle_.servo_actuator_id] =
      servo_.Torque(goal, d->qpos[vehicle_.servo_qpos_adr], d->qvel[vehicle_.servo_qvel_adr]);
}

void Simulation::UpdateStats(const Reference& ref) {
  const VehicleState& state = state_;
  stats_.path_length_m += (state.p_world_m - last_position_m_).norm();
  last_position_m_ = state.p_world_m;
  stats_.max_speed_mps = std::max(stats_.max_speed_mps, state.v_world_mps.head<2>().norm());
  const double yaw_rate = (state.q_world_body * state.w_body_radps).z();
  stats_.max_turn_rate_radps = std::max(stats_.max_turn_rate_radps, std::abs(yaw_rate));
  if (ref.phase != FlightPhase::kClimb && ref.phase != FlightPhase::kDescend) {
    stats_.max_tracking_error_m =
        std::max(stats_.max_tracking_error_m, (state.p_world_m - ref.p_m).norm());
  }
  stats_.landing_error_m = (state.p_world_m.head<2>() - setup_.mission.takeoff_xy_m).norm();
}

void Simulation::UpdateStatus(const Reference& ref) {
  if ((crash_ = monitor_->FindCrash(data_.get()))) {
    status_ = FlightStatus::kCrashed;
    return;
  }
  if (!touchdown_step_ && ref.phase == FlightPhase::kDescend &&
      monitor_->TouchesLandingSpot(data_.get())) {
    touchdown_step_ = steps_;
  }
  if (touchdown_step_ &&
      static_cast<double>(steps_ - *touchdown_step_) * timestep_s_ >= setup_.sim.after_landing_s) {
    status_ = FlightStatus::kLanded;
  } else if (time_s() > trajectory_->duration_s() + setup_.sim.time_margin_s) {
    status_ = FlightStatus::kTimedOut;
  }
}

void Simulation::Step() {
  if (!running()) return;
  const Reference ref = trajectory_->Sample(time_s());
  ApplyControls(ref, state_);
  culler_->Update(model_.get(), data_.get());
  mj_step(model_.get(), data_.get());
  ++steps_;
  state_ = ReadState();
  UpdateStats(ref);
  UpdateStatus(ref);
}

}  // namespace nodlab::sim
