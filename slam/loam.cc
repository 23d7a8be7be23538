#include "slam/loam.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace nodlab::slam {
namespace {

std::string Format(const char* fmt, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof(text), fmt, a, b);
  return text;
}

// Whether the sweeps' heading is held to the autopilot's: with its orientation, unless the
// heading's sigmas are both 0.
bool HoldsImuHeading(const SlamConfig& c) {
  return c.use_imu && c.imu.orientation &&
         (c.motion_sigma_imu_heading_rad > 0.0 || c.motion_sigma_imu_heading_per_turn > 0.0);
}

// The gyro's scale is learnt only where the sweeps' heading is held to the autopilot's; else the
// estimator is off, passes the attitude through and reports no sigma.
HeadingScaleConfig LearntWhereHeld(const SlamConfig& c) {
  HeadingScaleConfig learnt = c.heading_scale;
  learnt.enabled = learnt.enabled && HoldsImuHeading(c);
  return learnt;
}

// The map's turn sigma is computed only where the gyro's scale is learnt from it.
MappingConfig WithTurnSigma(const SlamConfig& c) {
  MappingConfig mapping = c.mapping;
  mapping.report_turn_sigma = mapping.report_turn_sigma || LearntWhereHeld(c).enabled;
  return mapping;
}

// The threaded mode's delay of the map's answer is its worker's own.
const SlamConfig& Checked(const SlamConfig& c) {
  if (c.mapping_latency_scans < 0 || (c.mapping_latency_scans > 0 && c.threaded_mapping)) {
    throw std::invalid_argument(
        "SlamConfig::mapping_latency_scans must be >= 0, and 0 with threaded_mapping");
  }
  return c;
}

}  // namespace

Loam::Loam(const SlamConfig& config, const sensors::LidarMount& mount,
           const Pose3& T_world_body_start)
    : config_(Checked(config)),
      mount_(mount),
      assembler_(config.sweeps, mount),
      imu_(config.imu),
      odometry_(config.odometry),
      mapping_(WithTurnSigma(config)),
      bias_(config.accel_bias),
      heading_scale_(LearntWhereHeld(config)),
      T_world_sweep_start_(T_world_body_start),
      worker_(config.threaded_mapping ? std::make_unique<MappingWorker>(mapping_) : nullptr) {}

void Loam::AddImu(const sensors::ImuSample& sample) {
  sensors::ImuSample corrected = sample;
  corrected.q_world_body = heading_scale_.Correct(sample.q_world_body);
  imu_.Add(corrected);
  Process();
}

// The share of a sweep's turn its heading's sigma grows by: the learnt scale's sigma where it is
// learnt, else the configured share.
double Loam::HeadingSigmaPerTurn() const {
  if (!UsesImuHeading()) return 0.0;
  const HeadingScaleConfig& learnt = heading_scale_.config();
  if (!learnt.enabled) return config_.motion_sigma_imu_heading_per_turn;
  return std::hypot(learnt.unmodelled_per_turn, heading_scale_.sigma());
}

bool Loam::UsesImuHeading() const { return HoldsImuHeading(config_); }

void Loam::AddServo(const sensors::ServoSample& sample) {
  assembler_.AddServo(sample);
  Process();
}

void Loam::AddScan(const sensors::LidarScan& scan) {
  assembler_.AddScan(scan);
  Process();
}

void Loam::Process() {
  CollectFinishedMapping(/*wait=*/false);
  const auto covered = [this](double t_s) { return !config_.use_imu || imu_.Covers(t_s); };
  // The check outside the stage: most samples bring no item, and a stage costs its observer two
  // clock reads.
  while (assembler_.HasNext(covered)) {
    std::optional<SweepItem> item;
    Features features;
    {
      const StageScope scope(observer_, SlamStage::kFeatures);
      item = assembler_.Next(covered);
      if (item && item->line) features = ExtractFeatures(*item->line, config_.features);
    }
    if (!item) return;
    sweep_t0_s_ = item->t0_s;
    if (item->kind == SweepItem::Kind::kSweepEnd) {
      FinishSweep(item->t1_s);
      continue;
    }
    ++stats_.scans;
    // A delayed answer is due after a count of lines, and one call may bring several; the
    // worker's is looked for once a call, as before.
    if (delayed_) CollectFinishedMapping(/*wait=*/false);
    if (item->line) AddLine(item->scan, *item->line, features);
  }
}

void Loam::AddLine(const sensors::LidarScan& scan, const ScanLine& line, const Features& f) {
  const int id = next_line_++;
  const auto add = [&](const std::vector<int>& indices, bool edge, std::vector<FeaturePoint>* out) {
    for (int i : indices) {
      const Eigen::Vector3d p =
          edge ? EdgePosition(line, i, config_.features) : line.points[i].p_body;
      out->push_back({p, line.points[i].t_s, id});
    }
  };
  add(f.sharp, true, &sweep_.sharp);
  add(f.less_sharp, true, &sweep_.less_sharp);
  add(f.flat, false, &sweep_.flat);
  add(f.less_flat, false, &sweep_.less_flat);
  // At the scan's middle, which lies before the sweep's end (that is how scans are assigned to
  // sweeps), so the sweep's final pose never comes out before an odometry pose.
  const double mid_s = scan.StepTime(scan.step_count() / 2);
  if (++lines_in_sweep_ % config_.scans_per_odometry == 0) RunOdometry(mid_s);
}

ImuSweep Loam::ImuFor(double t0_s, double t1_s) const {
  if (!config_.use_imu || !imu_.Covers(t0_s) || !imu_.Covers(t1_s)) return ImuSweep();
  // The de-skew takes out the bias the prior takes out: left in, a lateral bias turned the
  // heading (the school ring: 0.94 correlation between the learnt b_y and the heading error).
  return imu_.Sweep(t0_s, t1_s, bias_.bias_mps2());
}

// Within a sweep, the latest odometry extrapolated; at its start, the motion prediction.
Vector6d Loam::Guess(double t_s, const ImuSweep& imu, const MotionPrior& predicted) const {
  if (partial_t_s_ > sweep_t0_s_) {
    return WithImuRotation(partial_ * (t_s - sweep_t0_s_) / (partial_t_s_ - sweep_t0_s_), imu);
  }
  return predicted.mean;
}

// The sweep's motion from the velocity it started with, plus what the IMU measured over it.
MotionPrior Loam::Predict(double t1_s, const ImuSweep& imu) const {
  const double T = t1_s - sweep_t0_s_;
  MotionPrior prior;
  const bool with_imu = imu.active();
  prior.mean.head<3>() = last_motion_.head<3>() * T / last_duration_s_;
  prior.mean = WithImuRotation(prior.mean, imu);
  prior.mean.tail<3>() = velocity_mps_ * T + (with_imu ? imu.DisplacementWithout(bias_.bias_mps2())
                                                       : Eigen::Vector3d::Zero());
  const double rad =
      with_imu && config_.imu.orientation ? config_.motion_sigma_imu_rad : config_.motion_sigma_rad;
  const double m = with_imu ? config_.motion_sigma_imu_m : config_.motion_sigma_m;
  prior.sigma << rad, rad, rad, m, m, m;
  if (with_imu && config_.imu.orientation) {
    prior.heading_sigma_rad = std::hypot(config_.motion_sigma_imu_heading_rad,
                                         HeadingSigmaPerTurn() * imu.end_rotation().norm());
  }
  return prior;
}

// The velocity at the sweep's end, in the body frame there: the sweep's start velocity (what the
// mapped motion implies, given the IMU's share) plus the IMU's velocity change, weighed where the
// map did not see the motion.
void Loam::CarryVelocity(const Vector6d& x, double duration_s, const ImuSweep& imu,
                         const Eigen::Matrix3d* information) {
  const Eigen::Matrix3d R_start_end = MotionToPose(x).linear();
  if (imu.active()) {
    const Eigen::Vector3d& b = bias_.bias_mps2();
    const Eigen::Vector3d v0 = (x.tail<3>() - imu.DisplacementWithout(b)) / duration_s;
    WeighedVelocityChange dv{imu.VelocityChangeWithout(b), Eigen::Matrix3d::Identity()};
    if (information) dv = UnseenVelocityChange(dv.dv_mps, *information, config_.unseen_velocity);
    velocity_mps_ = R_start_end.transpose() * (v0 + dv.dv_mps);
    velocity_per_bias_ = R_start_end.transpose() * (imu.displacement_per_bias / duration_s -
                                                    dv.jacobian * imu.velocity_change_per_bias);
  } else {
    velocity_mps_ = R_start_end.transpose() * (x.tail<3>() / duration_s);
    velocity_per_bias_.setZero();
  }
}

// x turned as the IMU says since the sweep's start, when its orientation is used: the gyro holds
// the rotation to 0.1-0.2 degrees over a sweep, better than a solve from a partial sweep.
Vector6d Loam::WithImuRotation(const Vector6d& x, const ImuSweep& imu) const {
  Vector6d out = x;
  if (imu.active() && config_.imu.orientation) out.head<3>() = imu.end_rotation();
  return out;
}

void Loam::RunOdometry(double t_s) {
  if (!odometry_.has_reference() || t_s <= sweep_t0_s_) return;
  const StageScope scope(observer_, SlamStage::kOdometry);
  const ImuSweep imu = ImuFor(sweep_t0_s_, t_s);
  OdometryReport report;
  const MotionPrior predicted = Predict(t_s, imu);
  const Vector6d guess = Guess(t_s, imu, predicted);
  Vector6d x = odometry_.Estimate(Deskew(sweep_, imu, DeskewFor::kOdometry), sweep_t0_s_, t_s,
                                  guess, &report);
  ++stats_.odometry_runs;
  if (report.edge_matches + report.plane_matches < 10) {
    ++stats_.odometry_unmatched;
    Log(t_s, Format("odometry: %.0f correspondences, motion prior kept",
                    report.plane_matches + report.edge_matches));
    x = guess;
  } else {
    if (report.lm.degenerate_directions > 0) {
      ++stats_.odometry_degenerate;
      Log(t_s, Format("odometry: %.0f degenerate directions kept at the guess",
                      report.lm.degenerate_directions));
    }
    if (!report.lm.converged) {
      ++stats_.odometry_unconverged;
      Log(t_s, Format("odometry: not converged, last step %.2g", report.lm.last_step));
    }
  }
  if (config_.odometry_gate_sigma > 0.0 && !predicted.Admits(x, config_.odometry_gate_sigma)) {
    ++stats_.odometry_gated;
    Log(t_s, Format("odometry: %.2f m, %.3f rad off the prediction, prediction kept",
                    (x.tail<3>() - predicted.mean.tail<3>()).norm(),
                    (x.head<3>() - predicted.mean.head<3>()).norm()));
    x = predicted.mean;
  }
  partial_ = x;
  partial_t_s_ = t_s;
  // The pose put out turns as the IMU says (the odometry's own poses were tilted 0.5-0.65 degrees
  // RMS on the default mission). Only the output: the position, and the motion handed on to the
  // mapping, stay the odometry's.
  poses_.push_back({t_s, T_world_sweep_start_ * MotionToPose(WithImuRotation(x, imu))});
}

// The sweep's end pose replaces the odometry's pose at (or after) that instant.
void Loam::EndSweepPose(double t1_s, const Pose3& T_world_end) {
  while (!poses_.empty() && poses_.back().t_s >= t1_s) poses_.pop_back();
  poses_.push_back({t1_s, T_world_end});
}

void Loam::FinishSweep(double t1_s) {
  if (t1_s <= sweep_t0_s_) return;
  // Threaded mode: the previous sweep's mapping first, so that this sweep's final odometry runs
  // against the reference and start pose the map gave, not a mixture of the map's and the
  // odometry's. At most one sweep is being mapped.
  CollectFinishedMapping(/*wait=*/true);
  RunOdometry(t1_s);
  const ImuSweep imu = ImuFor(sweep_t0_s_, t1_s);
  MappingJob job = PrepareMapping(t1_s, imu);
  if (worker_) {
    StartProvisionally(job);
    worker_->Start(std::move(job), observer_);
  } else {
    {
      const StageScope scope(observer_, SlamStage::kMapping);
      RunMappingJob(mapping_, &job);
    }
    if (config_.mapping_latency_scans > 0) {
      StartProvisionally(job);
      delayed_ = std::move(job);
    } else {
      TakeMapping(job);
      EndSweepPose(t1_s, job.T_world_end);
    }
  }
  StartNextSweep(t1_s);
}

MappingJob Loam::PrepareMapping(double t1_s, const ImuSweep& imu) const {
  MappingJob job;
  job.t0_s = sweep_t0_s_;
  job.t1_s = t1_s;
  job.T_world_start = T_world_sweep_start_;
  job.prior = Predict(t1_s, imu);
  job.prior_per_bias = (t1_s - sweep_t0_s_) * velocity_per_bias_;
  if (imu.active()) {
    job.prior.up_start_body = imu.up_start_body;
    job.prior_per_bias -= imu.displacement_per_bias;
  }
  job.guess = odometry_.has_reference() ? partial_ : job.prior.mean;
  job.deskewed = Deskew(sweep_, imu, DeskewFor::kMapping);
  job.imu = imu;
  return job;
}

// The threaded mode's stand-in until the map answers: the sweep as the odometry saw it.
void Loam::StartProvisionally(const MappingJob& job) {
  const Pose3 T_end = job.T_world_start * MotionToPose(job.guess);
  odometry_.SetReference(ProjectToEnd(job.deskewed, job.t0_s, job.t1_s, job.guess));
  EndSweepPose(job.t1_s, job.T_world_start * MotionToPose(WithImuRotation(job.guess, job.imu)));
  CarryVelocity(job.guess, job.t1_s - job.t0_s, job.imu);
  last_motion_ = job.guess;
  last_duration_s_ = job.t1_s - job.t0_s;
  T_world_sweep_start_ = T_end;
}

// What the map found for a sweep becomes the start of the one after it.
void Loam::TakeMapping(const MappingJob& job) {
  const Vector6d x = job.ex.tail<6>();
  odometry_.SetReference(job.projected);
  RegisteredSweep done{job.t1_s, job.T_world_end, mount_.BodyFromLidar(0.0).translation(),
                       job.projected.edges};
  done.points_body.insert(done.points_body.end(), job.projected.planes.begin(),
                          job.projected.planes.end());
  sweeps_.push_back(std::move(done));
  ++stats_.sweeps;
  const MappingReport& report = job.report;
  if (!report.registered && stats_.sweeps > 1) {
    ++stats_.mapping_unregistered;
    Log(job.t1_s, Format("mapping: %.0f correspondences, odometry pose kept",
                         report.edge_matches + report.plane_matches));
  } else if (report.registered) {
    if (report.lm.degenerate_directions > 0) {
      ++stats_.mapping_degenerate;
      Log(job.t1_s, Format("mapping: %.0f degenerate directions left to the odometry",
                           report.lm.degenerate_directions));
    }
    if (!report.lm.converged) {
      ++stats_.mapping_unconverged;
      Log(job.t1_s, Format("mapping: not converged, last step %.2g", report.lm.last_step));
    }
  }
  // What the prior missed, where the map saw it, teaches the bias, before the velocity that the
  // next prior starts from is carried with it.
  if (report.registered && stats_.sweeps > 1 && job.imu.active()) {
    bias_.Update(job.t1_s - job.t0_s, x.tail<3>() - job.prior.mean.tail<3>(), job.prior_per_bias,
                 report.translation_information);
  }
  if (report.registered && stats_.sweeps > 1 && job.imu.active() &&
      heading_scale_.config().enabled) {
    LearnHeadingScale(job);
  }
  // The next sweep starts where this one ended, in the body frame at t1.
  CarryVelocity(x, job.t1_s - job.t0_s, job.imu,
                report.registered ? &report.translation_information : nullptr);
  last_motion_ = x;
  last_duration_s_ = job.t1_s - job.t0_s;
  T_world_sweep_start_ = job.T_world_end;
}

// The map's own turn: the mapped one is the prior's and the map's weighed by their sigmas, so
// the map's is the mapped turn moved away from the prior's by their variances' ratio.
void Loam::LearnHeadingScale(const MappingJob& job) {
  const double map_sigma_rad = job.report.turn_sigma_rad;
  const double prior_sigma_rad = job.prior.heading_sigma_rad;
  if (!(map_sigma_rad > 0.0 && prior_sigma_rad > 0.0)) return;
  const Eigen::Matrix3d R_world_start = job.T_world_start.linear();
  const double imu_turn_rad = (R_world_start * job.prior.mean.head<3>()).z();
  const double mapped_turn_rad = (R_world_start * job.ex.tail<6>().head<3>()).z();
  const double map_turn_rad = mapped_turn_rad + (mapped_turn_rad - imu_turn_rad) *
                                                    std::pow(map_sigma_rad / prior_sigma_rad, 2);
  heading_scale_.Update(job.t1_s - job.t0_s, imu_turn_rad, map_turn_rad, map_sigma_rad);
}

// Takes up the map's answer once it is there, or with wait now: the worker's (threaded mode), or
// the delayed one's once SlamConfig::mapping_latency_scans lines of the next sweep are in.
void Loam::CollectFinishedMapping(bool wait) {
  if (delayed_) {
    if (wait || lines_in_sweep_ >= config_.mapping_latency_scans) {
      TakeMapping(*delayed_);
      delayed_.reset();
    }
    return;
  }
  if (!worker_ || !worker_->in_flight()) return;
  if (wait) {
    TakeMapping(worker_->Take());
  } else if (std::optional<MappingJob> job = worker_->TakeIfDone()) {
    TakeMapping(*job);
  }
}

void Loam::StartNextSweep(double t_s) {
  partial_.setZero();
  partial_t_s_ = t_s;
  sweep_.Clear();
  lines_in_sweep_ = 0;
  imu_.DropBefore(t_s - 1.0);
}

void Loam::Finish() {
  if (std::optional<SweepItem> end = assembler_.Finish()) {
    sweep_t0_s_ = end->t0_s;
    FinishSweep(end->t1_s);
  }
  CollectFinishedMapping(/*wait=*/true);
}

Loam::~Loam() {
  // The worker writes to this object's map: it must be done (its job finished, its thread
  // ended) before the map goes. The member order ensures it too; this says it.
  worker_.reset();
}

std::vector<RegisteredSweep> Loam::TakeSweeps() {
  std::vector<RegisteredSweep> out = std::move(sweeps_);
  sweeps_.clear();
  return out;
}

std::vector<PoseEstimate> Loam::TakePoses() {
  std::vector<PoseEstimate> out = std::move(poses_);
  poses_.clear();
  return out;
}

}  // namespace nodlab::slam
