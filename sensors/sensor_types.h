// The data the sensors give, as the flight computer receives it. These plain structs are the one
// interface between the simulated sensors, the HIL drivers of the real ones, recorded logs and the
// SLAM core, so they hold what the devices report (integer ranges, encoder ticks) plus the
// timestamps the host assigns, and nothing the simulator alone knows.
//
// Frames follow slam/frames.h: the IMU reports in the body frame (FLU); the LiDAR scan lies in the
// lidar frame's x-y plane, angle measured about +z from +x (step 540).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace nodlab::sensors {

// Hokuyo UTM-30LX(-EW) scan geometry (SCIP `PP`: AMIN 0, AMAX 1080, AFRT 540, ARES 1440,
// SCAN 2400 rpm).
struct Utm30lx {
  static constexpr int kSteps = 1081;
  static constexpr int kFrontStep = 540;
  static constexpr int kStepsPerRevolution = 1440;
  static constexpr double kScanPeriodS = 0.025;
  static constexpr double kStepPeriodS = kScanPeriodS / kStepsPerRevolution;
  static constexpr double kStepAngleRad = 2.0 * M_PI / kStepsPerRevolution;
  static constexpr double kMinRangeM = 0.023;  // DMIN 23 mm
  static constexpr double kMaxRangeM = 60.0;   // DMAX 60000 mm
  static constexpr uint32_t kMaxIntensity = (1u << 18) - 1;
  static constexpr int kMaxEchoes = 3;  // -EW multi-echo

  // Beam angle of a step about the lidar frame's +z [rad]; step 540 is straight ahead.
  static double StepAngleRad(int step) { return (step - kFrontStep) * kStepAngleRad; }
};

// One revolution's measurements. Range 0 means no return (the real sensor reports an error code
// below 23 mm there). Ranges are metres as float: the wire's whole millimetres convert exactly
// back (llround(range_m * 1000)), and a simulated sensor with quantisation off can give more.
struct LidarScan {
  // Host time at which step 0 was measured [s].
  double t_s = 0.0;
  // Time between consecutive steps [s]; step i was measured at t_s + i * step_period_s.
  double step_period_s = Utm30lx::kStepPeriodS;
  // The sensor's own clock at step 0: milliseconds, 24 bits, wrapping (SCIP timestamp).
  uint32_t timestamp_ms = 0;
  // Echoes per step: 1, or 3 on the -EW in multi-echo mode.
  int echo_count = 1;
  // range_m[step * echo_count + echo], nearest echo first; 0 = no echo.
  std::vector<float> range_m;
  // Unitless 18-bit return strength, same layout as range_m.
  std::vector<uint32_t> intensity;

  int step_count() const { return echo_count ? static_cast<int>(range_m.size()) / echo_count : 0; }
  double StepTime(int step) const { return t_s + step * step_period_s; }
  float Range(int step, int echo = 0) const { return range_m[step * echo_count + echo]; }
  uint32_t Intensity(int step, int echo = 0) const { return intensity[step * echo_count + echo]; }
};

// Dynamixel AX-18A present position: 1024 ticks over 300 degrees, tick 512 at the centre, which
// the mount places at servo angle 0 (the LiDAR level).
struct Ax18a {
  static constexpr int kCentreTick = 512;
  static constexpr int kMaxTick = 1023;
  static constexpr double kRadPerTick = (300.0 / 1024.0) * M_PI / 180.0;

  static double TickToRad(uint16_t tick) { return (tick - kCentreTick) * kRadPerTick; }
};

// One encoder reading. The position was latched `latency` before the host received it at t_s;
// the driver knows that latency, so it is part of the configuration, not of the sample.
struct ServoSample {
  double t_s = 0.0;
  uint16_t position_tick = Ax18a::kCentreTick;
};

// One Pixhawk IMU output (HIGHRES_IMU plus ATTITUDE_QUATERNION), body frame FLU.
struct ImuSample {
  double t_s = 0.0;
  // Mean angular rate over the sample interval [rad/s].
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  // Mean specific force (acceleration minus gravity) over the sample interval [m/s^2]; about
  // +9.81 on z at rest.
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  // The autopilot's attitude estimate, world from body (world z up).
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
};

// What the sensors gave over some interval (since a rig's last Drain, one batch of a log), each
// stream in time order. The SLAM core takes them in this order: IMU, encoder, scans.
struct SensorStreams {
  std::vector<LidarScan> scans;
  std::vector<ServoSample> servo;
  std::vector<ImuSample> imu;
};

// Where the LiDAR sits on the airframe: the extrinsic calibration of the nodding mount. The servo
// turns the hinge frame about `axis_hinge` (unit); at servo angle 0 the hinge frame is
// T_body_hinge and the optical centre is T_hinge_lidar from it.
struct LidarMount {
  Eigen::Isometry3d T_body_hinge = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_hinge = Eigen::Vector3d::UnitY();
  Eigen::Isometry3d T_hinge_lidar = Eigen::Isometry3d::Identity();

  // BodyFromLidar(servo_angle_rad) * p_lidar for one point, by Rodrigues' formula about the hinge
  // axis: one sine and cosine per point instead of a matrix and two matrix products.
  Eigen::Vector3d BodyPoint(double servo_angle_rad, const Eigen::Vector3d& p_lidar) const {
    return BodyPoint(std::cos(servo_angle_rad), std::sin(servo_angle_rad), p_lidar);
  }
  // The same from the angle's cosine c and sine s, for a caller that has them cheaper.
  Eigen::Vector3d BodyPoint(double c, double s, const Eigen::Vector3d& p_lidar) const {
    const Eigen::Vector3d q = T_hinge_lidar * p_lidar;
    const Eigen::Vector3d turned =
        q * c + axis_hinge.cross(q) * s + axis_hinge * (axis_hinge.dot(q) * (1.0 - c));
    return T_body_hinge * turned;
  }

  Eigen::Isometry3d BodyFromLidar(double servo_angle_rad) const {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(servo_angle_rad, axis_hinge).toRotationMatrix();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = T_body_hinge.linear() * turn * T_hinge_lidar.linear();
    T.translation() =
        T_body_hinge.linear() * (turn * T_hinge_lidar.translation()) + T_body_hinge.translation();
    return T;
  }
};

}  // namespace nodlab::sensors
