// LOAM for the nodding UTM-30LX with the paper's IMU compensator, fed with the sensors' own data
// (scans with per-step time, encoder samples, IMU samples) and giving poses and a map. It reads
// no clock and knows nothing of the simulator: the same object runs in the lockstep loop, on a
// recorded log and in flight.
//
// Pipeline, in the order data flows: encoder samples -> servo track and sweep boundaries (the
// servo's reversals); each scan -> a scan line of 3D points on the airframe -> eq. (1) features;
// every few scan lines -> odometry over the sweep so far; at each sweep's end -> final odometry,
// de-skew to the end, mapping against the map around the vehicle. Poses come out at the odometry
// rate as the mapping pose composed with the odometry since (LOAM's transform maintenance).
//
// Two modes. Lockstep (the default, deterministic): mapping runs synchronously at each sweep's
// end, so results never depend on thread timing. Threaded real-time (flight): as in LOAM, mapping
// runs on a worker thread while odometry goes on with the next sweep from the odometry's own end
// pose; the map's correction is taken up as soon as the worker is done, at the latest at the next
// sweep's end. Results then depend on when the worker finishes. The worker is one thread, owned
// by this object for its whole life (MappingWorker).
#pragma once

#include <cassert>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sensors/sensor_types.h"
#include "slam/accel_bias_estimator.h"
#include "slam/feature_extractor.h"
#include "slam/frames.h"
#include "slam/heading_scale_estimator.h"
#include "slam/imu_compensator.h"
#include "slam/lidar_mapping.h"
#include "slam/lidar_odometry.h"
#include "slam/mapping_job.h"
#include "slam/mapping_worker.h"
#include "slam/stage_observer.h"
#include "slam/sweep_assembler.h"
#include "slam/unseen_velocity.h"

namespace nodlab::slam {

struct SlamConfig {
  // Sweeps and scan lines from the encoder and LiDAR streams (latency, reversal detection).
  SweepAssemblerConfig sweeps;
  FeatureConfig features;
  OdometryConfig odometry;
  MappingConfig mapping;
  ImuCompensatorConfig imu;
  // The accelerometer's bias, learnt where the map sees the motion and removed from the prior.
  AccelBiasConfig accel_bias;
  // The gyro's scale-factor error in the autopilot's heading, learnt where the map sees the turn
  // and taken out of the attitude (with the IMU's orientation only; on by default).
  HeadingScaleConfig heading_scale;
  // Along directions the map does not see, the velocity carried into the next sweep takes the
  // IMU's change only as far as it stands clear of the IMU's error (slam/unseen_velocity.h).
  UnseenVelocityConfig unseen_velocity;
  // Use the IMU compensator at all; false is LOAM alone (constant-velocity de-skew).
  bool use_imu = true;
  // Odometry runs every this many scan lines (10 = 4 Hz at 40 scans/s), and at each sweep's end.
  int scans_per_odometry = 10;
  // Map on a worker thread, in parallel with the odometry (flight); false maps in lockstep.
  bool threaded_mapping = false;
  // Lockstep only: each sweep is still mapped at its end, but the odometry is given the map's
  // answer only this many scan lines into the next sweep (at the latest at that sweep's end),
  // going on from the odometry's own end pose meanwhile, as the threaded mode does while its
  // worker maps. The threaded mode's timing, chosen and repeatable: in flight the worker answers
  // within the first scan (a sweep's mapping costs about 9 ms, a scan takes 25 ms), while a
  // simulator running faster than real time gets answers 12-40 scans late. 0: at once.
  int mapping_latency_scans = 0;
  // The sweep's motion predicted from the velocity the previous sweep ended with: with the IMU
  // (its displacement and rotation over the sweep added), and without (constant velocity).
  // Sigmas of that prediction [m, rad]. The vehicle starts at rest. With the IMU, the autopilot's
  // 0.2 degree tilt error leaks 0.034 m/s^2 of gravity and the accelerometer keeps a bias of
  // about 0.03 m/s^2 after calibration: together about 0.1 m over a one-second sweep, carried
  // into the next through the velocity.
  double motion_sigma_imu_m = 0.15;
  double motion_sigma_imu_rad = 0.01;
  // With the IMU's orientation, the heading's part of that rotation is held tighter than its
  // tilt [rad]: the autopilot's heading walks by about 1e-3 rad a second (sensors/imu_model.h)
  // where its tilt error changes by 0.002, and the map corrects the tilt through gravity anyway.
  // Plus this share of the sweep's turn, for a gyro's scale-factor error (the MPU-6000's is up
  // to 3 % and autopilots calibrate only its offsets; the simulated one's sigma is 1 %), when
  // the scale is not learnt (heading_scale, on by default), whose sigma otherwise takes its place.
  double motion_sigma_imu_heading_rad = 0.0015;
  double motion_sigma_imu_heading_per_turn = 0.01;
  double motion_sigma_m = 0.5;
  double motion_sigma_rad = 0.2;
  // An odometry answer farther than this many of the prediction's sigmas from it, on any axis,
  // is replaced by the prediction; 0: never.
  double odometry_gate_sigma = 5.0;
};

struct PoseEstimate {
  double t_s = 0.0;
  Pose3 T_world_body = Pose3::Identity();
};

// A sweep as it joined the map: its feature points de-skewed into the body frame at its end.
struct RegisteredSweep {
  double t_s = 0.0;
  Pose3 T_world_body = Pose3::Identity();
  Eigen::Vector3d lidar_origin_body = Eigen::Vector3d::Zero();  // where the beams came from
  std::vector<Eigen::Vector3d> points_body;
};

// Something that went wrong, with its time; the pose carried on from the motion prior.
struct SlamEvent {
  double t_s = 0.0;
  std::string what;
};

struct SlamStats {
  int scans = 0;
  int sweeps = 0;
  int odometry_runs = 0;
  int odometry_degenerate = 0;   // solved with a direction left to the prior
  int odometry_unmatched = 0;    // too few correspondences: the prior was kept
  int odometry_unconverged = 0;  // the solver was still moving when its iterations ran out
  int odometry_gated = 0;        // too far from the IMU's prediction: the prediction was kept
  int mapping_degenerate = 0;
  int mapping_unregistered = 0;  // too few correspondences: the odometry pose was kept
  int mapping_unconverged = 0;
};

class Loam {
 public:
  Loam(const SlamConfig& config, const sensors::LidarMount& mount, const Pose3& T_world_body_start);
  ~Loam();
  Loam(const Loam&) = delete;
  Loam& operator=(const Loam&) = delete;

  void AddImu(const sensors::ImuSample& sample);
  void AddServo(const sensors::ServoSample& sample);
  void AddScan(const sensors::LidarScan& scan);
  // Ends the current sweep with what it has (end of the log or flight) and waits for its mapping.
  void Finish();

  std::vector<PoseEstimate> TakePoses();
  // The sweeps registered since the last call, for map outputs (occupancy grids, logs).
  std::vector<RegisteredSweep> TakeSweeps();
  // Told when each stage begins and ends (for benchmarks and CPU accounting); null for none. In
  // the threaded mode, the mapping stage is reported from the worker's thread (stage_observer.h).
  void set_stage_observer(StageObserver* observer) { observer_ = observer; }
  const std::vector<SlamEvent>& events() const { return events_; }
  const SlamStats& stats() const { return stats_; }
  // The accelerometer bias the prior removes [m/s^2], body frame.
  const Eigen::Vector3d& accel_bias_mps2() const { return bias_.bias_mps2(); }
  const HeadingScaleEstimator& heading_scale() const { return heading_scale_; }
  // The map. In the threaded mode, read it only after Finish(): the worker may be adding to it.
  const LidarMapping& mapping() const {
    assert(!(worker_ && worker_->in_flight()) && "the worker may be adding to the map");
    return mapping_;
  }

 private:
  void Process();
  void AddLine(const sensors::LidarScan& scan, const ScanLine& line, const Features& features);
  void RunOdometry(double t_s);
  void FinishSweep(double t1_s);
  void EndSweepPose(double t1_s, const Pose3& T_world_end);
  MappingJob PrepareMapping(double t1_s, const ImuSweep& imu) const;
  void StartProvisionally(const MappingJob& job);
  void TakeMapping(const MappingJob& job);
  void CollectFinishedMapping(bool wait);
  void LearnHeadingScale(const MappingJob& job);
  void StartNextSweep(double t_s);
  ImuSweep ImuFor(double t0_s, double t1_s) const;
  bool UsesImuHeading() const;
  double HeadingSigmaPerTurn() const;
  Vector6d Guess(double t_s, const ImuSweep& imu, const MotionPrior& predicted) const;
  MotionPrior Predict(double t1_s, const ImuSweep& imu) const;
  Vector6d WithImuRotation(const Vector6d& x, const ImuSweep& imu) const;
  // information: the mapping's translation information for the sweep. Null (the IMU's whole
  // change) before the map has answered, and for a sweep it did not register, whose pose is
  // then the odometry's, which saw the motion against the previous sweep.
  void CarryVelocity(const Vector6d& x, double duration_s, const ImuSweep& imu,
                     const Eigen::Matrix3d* information = nullptr);
  void Log(double t_s, const std::string& what) { events_.push_back({t_s, what}); }

  SlamConfig config_;
  sensors::LidarMount mount_;
  SweepAssembler assembler_;
  ImuCompensator imu_;
  LidarOdometry odometry_;
  LidarMapping mapping_;

  SweepFeatures sweep_;
  double sweep_t0_s_ = 0.0;
  int lines_in_sweep_ = 0;
  int next_line_ = 0;
  // The last sweep's motion and duration: the constant-velocity prior.
  Vector6d last_motion_ = Vector6d::Zero();
  double last_duration_s_ = 1.0;
  Vector6d partial_ = Vector6d::Zero();                     // latest odometry within the sweep
  Eigen::Vector3d velocity_mps_ = Eigen::Vector3d::Zero();  // at the sweep's start, body frame
  // How velocity_mps_ would change per m/s^2 more of the bias estimate [s].
  Eigen::Matrix3d velocity_per_bias_ = Eigen::Matrix3d::Zero();
  AccelBiasEstimator bias_;
  HeadingScaleEstimator heading_scale_;
  double partial_t_s_ = 0.0;
  Pose3 T_world_sweep_start_;  // mapping pose of the body at the sweep's start

  // Threaded mode only (null in lockstep). After mapping_, so that it is gone, its job done,
  // before the map it writes to.
  std::unique_ptr<MappingWorker> worker_;
  // Lockstep with SlamConfig::mapping_latency_scans: a mapped sweep whose answer is not yet taken.
  std::optional<MappingJob> delayed_;

  StageObserver* observer_ = nullptr;
  std::vector<PoseEstimate> poses_;
  std::vector<RegisteredSweep> sweeps_;
  std::vector<SlamEvent> events_;
  SlamStats stats_;
};

}  // namespace nodlab::slam
