#include "cli/slam_session.h"

namespace nodlab::cli {
namespace {

slam::Pose3 BodyPose(const sim::Simulation& sim) {
  const sim::BodyPose pose = sim.body_pose();
  slam::Pose3 T = slam::Pose3::Identity();
  T.linear() = pose.q_world_body.toRotationMatrix();
  T.translation() = pose.p_world_m;
  return T;
}

}  // namespace

SlamSession::SlamSession(const scenario::Scenario& scenario, const sim::Simulation& sim,
                         const std::string& out_dir)
    : rig_(sim, scenario.sensors, scenario.seed) {
  // The estimate starts from the take-off pose, so it shares ground_truth.tum's frame.
  feed_ = std::make_unique<SlamFeed>(scenario, rig_.mount(), sim.time_s(), BodyPose(sim), out_dir);
  if (scenario.output.export_sensors) {
    export_ = std::make_unique<SensorExport>(out_dir + "/export", scenario, rig_.mount(), sim);
  }
  if (scenario.output.record_sensors) {
    io::SensorLogHeader header;
    header.scenario_yaml = scenario::ScenarioToYaml(scenario);
    header.mount = rig_.mount();
    header.t_start_s = sim.time_s();
    header.T_world_body_start = BodyPose(sim);
    log_ = std::make_unique<io::SensorLogWriter>(out_dir + "/sensors.nlog", header);
  }
}

void SlamSession::Observe(const sim::Simulation& sim) {
  rig_.Observe(sim);
  sensors::SensorStreams streams = rig_.Drain();
  if (export_) {
    // The true motion at every step; the same samples, in the order the SLAM gets them.
    export_->ObserveTruth(sim);
    export_->Add(streams);
  }
  if (log_) log_->Add(streams);
  feed_->Add(streams);
}

void SlamSession::Finish(const std::string& out_dir) {
  feed_->Finish(out_dir);
  if (export_) export_->Finish();
  if (log_) log_->Finish();
}

}  // namespace nodlab::cli
