#include "sensors/sensor_rig.h"

#include "sensors/lidar_mount.h"

namespace nodlab::sensors {
namespace {

// Each sensor's random stream, independent of the others so switching one off leaves the rest.
uint64_t StreamSeed(uint64_t seed, uint64_t stream) {
  uint64_t x = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

constexpr double kScanSpanS = (Utm30lx::kSteps - 1) * Utm30lx::kStepPeriodS;

}  // namespace

SensorRig::SensorRig(const sim::Simulation& sim, const SensorConfig& config, uint64_t seed)
    : config_(config),
      mount_(MountFromModel(sim.model(), sim.vehicle())),
      world_(std::make_unique<SensedWorld>(
          sim.model(), config.lidar_sees_airframe ? sim.vehicle().body_id : -1)),
      lidar_(config.lidar, world_.get(), StreamSeed(seed, 0)),
      encoder_(config.encoder, StreamSeed(seed, 1)),
      imu_(config.imu, StreamSeed(seed, 2)),
      vibration_(config.vibration),
      // A scan and the encoder's latency fit with room to spare.
      history_(2.0 * Utm30lx::kScanPeriodS + config.encoder.latency_s) {
  const mjtNum* g = sim.model()->opt.gravity;
  gravity_world_mps2_ = Eigen::Vector3d(g[0], g[1], g[2]);
  previous_ = Sample(sim);
  previous_v_world_mps_ = Eigen::Vector3d(sim.data()->qvel + sim.vehicle().root_qvel_adr);
  history_.Add(previous_);
}

MotionSample SensorRig::Sample(const sim::Simulation& sim) const {
  const sim::BodyPose pose = sim.body_pose();
  return MotionSample{sim.time_s(), pose.p_world_m, pose.q_world_body, sim.servo_angle_rad()};
}

void SensorRig::Observe(const sim::Simulation& sim) {
  const MotionSample now = Sample(sim);
  history_.Add(now);
  ObserveImu(sim, now);
  previous_ = now;
  EmitDue();
}

// MuJoCo's Euler step changes velocity by the step's acceleration, then moves with the new
// velocity, so the velocity difference is the exact mean acceleration over the step and the new
// angular velocity the exact mean rate.
void SensorRig::ObserveImu(const sim::Simulation& sim, const MotionSample& now) {
  const double dt_s = now.t_s - previous_.t_s;
  const mjtNum* qvel = sim.data()->qvel;
  const int adr = sim.vehicle().root_qvel_adr;
  const Eigen::Vector3d v_world(qvel + adr);
  const Eigen::Vector3d a_world = (v_world - previous_v_world_mps_) / dt_s;
  previous_v_world_mps_ = v_world;
  const Eigen::Quaterniond q_mid =
      Interpolate(previous_, now, previous_.t_s + 0.5 * dt_s).q_world_body;
  ImuTruth truth;
  truth.t_s = now.t_s;
  truth.dt_s = dt_s;
  truth.specific_force_body_mps2 = q_mid.inverse() * (a_world - gravity_world_mps2_) +
                                   vibration_.Step(qvel[sim.vehicle().servo_qvel_adr], dt_s);
  truth.angular_velocity_body_radps = Eigen::Vector3d(qvel + adr + 3);
  truth.q_world_body = now.q_world_body;
  if (std::optional<ImuSample> sample = imu_.Add(truth)) out_.imu.push_back(*sample);
}

void SensorRig::EmitDue() {
  const double latest = history_.latest_t_s();
  const double poll_period_s = 1.0 / config_.encoder.poll_rate_hz;
  for (;;) {
    const double latch_s = static_cast<double>(next_poll_) * poll_period_s;
    if (latch_s > latest) break;
    out_.servo.push_back(
        {latch_s + config_.encoder.latency_s, encoder_.Read(history_.At(latch_s).servo_angle_rad)});
    ++next_poll_;
  }
  for (;;) {
    const double start_s = static_cast<double>(next_scan_) * Utm30lx::kScanPeriodS;
    if (start_s + kScanSpanS > latest) break;
    ScanOrigins(history_, mount_, start_s, &origins_);
    out_.scans.push_back(lidar_.Scan(start_s, next_scan_, origins_));
    ++next_scan_;
  }
}

SensorStreams SensorRig::Drain() {
  SensorStreams drained = std::move(out_);
  out_ = SensorStreams{};
  return drained;
}

namespace {

// The LiDAR's pose, in the world and on the airframe, composed exactly at one physics sample.
struct LidarPoseSample {
  double t_s;
  Eigen::Quaterniond q_world_lidar, q_body_lidar;
  Eigen::Vector3d p_world_lidar, p_body_lidar;
};

LidarPoseSample LidarPoseAt(const MotionSample& s, const LidarMount& mount) {
  const Eigen::Isometry3d T_body_lidar = mount.BodyFromLidar(s.servo_angle_rad);
  LidarPoseSample p;
  p.t_s = s.t_s;
  p.q_body_lidar = Eigen::Quaterniond(T_body_lidar.linear());
  p.p_body_lidar = T_body_lidar.translation();
  p.q_world_lidar = s.q_world_body * p.q_body_lidar;
  p.p_world_lidar = s.q_world_body * p.p_body_lidar + s.p_world_body;
  return p;
}

Eigen::Quaterniond Nlerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double w) {
  const double sign = a.dot(b) < 0.0 ? -1.0 : 1.0;
  Eigen::Quaterniond q;
  q.coeffs() = (1.0 - w) * a.coeffs() + sign * w * b.coeffs();
  return q.normalized();
}

}  // namespace

// The LiDAR's pose is composed exactly at each physics sample and interpolated between them
// (normalised quaternion and linear translation). Over one 1 ms step this differs from
// interpolating the airframe and the servo separately by well under a micrometre at 10 m.
void ScanOrigins(const MotionHistory& history, const LidarMount& mount, double t_start_s,
                 std::vector<BeamOrigin>* origins) {
  const double t_end_s = t_start_s + (Utm30lx::kSteps - 1) * Utm30lx::kStepPeriodS;
  std::vector<LidarPoseSample> poses;
  for (const MotionSample& s : history.Bracket(t_start_s, t_end_s)) {
    poses.push_back(LidarPoseAt(s, mount));
  }
  origins->resize(Utm30lx::kSteps);
  size_t after = 0;
  for (int i = 0; i < Utm30lx::kSteps; ++i) {
    const double t = t_start_s + i * Utm30lx::kStepPeriodS;
    while (poses[after].t_s < t) ++after;
    const LidarPoseSample& b = poses[after];
    const LidarPoseSample& a = poses[after > 0 ? after - 1 : 0];
    const double w = after > 0 ? (t - a.t_s) / (b.t_s - a.t_s) : 1.0;
    BeamOrigin& o = (*origins)[i];
    o.T_world_lidar.linear() = Nlerp(a.q_world_lidar, b.q_world_lidar, w).toRotationMatrix();
    o.T_world_lidar.translation() = a.p_world_lidar + w * (b.p_world_lidar - a.p_world_lidar);
    o.T_body_lidar.linear() = Nlerp(a.q_body_lidar, b.q_body_lidar, w).toRotationMatrix();
    o.T_body_lidar.translation() = a.p_body_lidar + w * (b.p_body_lidar - a.p_body_lidar);
  }
}

}  // namespace nodlab::sensors
