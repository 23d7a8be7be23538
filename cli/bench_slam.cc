// `nodlab bench slam`: the SLAM core's cost. The default mission's sensor stream is generated
// once and kept in memory; then LOAM alone runs over it on one thread, timed by thread CPU time
// per stage through the core's stage hook (the core itself reads no clock).
#include <array>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/bench_command.h"
#include "cli/cpu_time.h"
#include "cli/peak_memory.h"
#include "cli/prepared_run.h"
#include "sensors/lidar_mount.h"
#include "sensors/sensor_rig.h"
#include "slam/loam.h"

namespace nodlab::cli {
namespace {

class StageClock : public slam::StageObserver {
 public:
  void Begin(slam::SlamStage stage) override { start_[Index(stage)] = ThreadCpuSeconds(); }
  void End(slam::SlamStage stage) override {
    total_s_[Index(stage)] += ThreadCpuSeconds() - start_[Index(stage)];
  }
  double total_s(slam::SlamStage stage) const { return total_s_[Index(stage)]; }

 private:
  static int Index(slam::SlamStage stage) { return static_cast<int>(stage); }
  std::array<double, slam::kSlamStageCount> start_{}, total_s_{};
};

struct Recording {
  std::vector<sensors::SensorStreams> per_step;  // what each physics step produced
  double sim_s = 0.0;
  slam::Pose3 start = slam::Pose3::Identity();
};

Recording Record(PreparedRun& run) {
  sim::Simulation& sim = *run.simulation;
  Recording rec;
  rec.start.linear() = sim.body_pose().q_world_body.toRotationMatrix();
  rec.start.translation() = sim.body_pose().p_world_m;
  sensors::SensorRig rig(sim, run.scenario.sensors, run.scenario.seed);
  while (sim.running()) {
    sim.Step();
    rig.Observe(sim);
    sensors::SensorStreams s = rig.Drain();
    if (!s.scans.empty() || !s.servo.empty() || !s.imu.empty())
      rec.per_step.push_back(std::move(s));
  }
  rec.sim_s = sim.time_s();
  return rec;
}

}  // namespace

int BenchSlam(const std::string& scenario_path, bool json) {
  PreparedRun run = PrepareRun(scenario_path, {});
  const Recording rec = Record(run);
  const sensors::LidarMount mount =
      sensors::MountFromModel(run.simulation->model(), run.simulation->vehicle());
  const double rss_before_mb = PeakRssMb();
  // One thread by definition: the lockstep mode, whatever the scenario asks for.
  slam::SlamConfig config = scenario::ResolvedSlamConfig(run.scenario);
  config.threaded_mapping = false;
  slam::Loam loam(config, mount, rec.start);
  StageClock clock;
  loam.set_stage_observer(&clock);
  const double cpu_start = ThreadCpuSeconds();
  for (const sensors::SensorStreams& s : rec.per_step) {
    for (const sensors::ImuSample& x : s.imu) loam.AddImu(x);
    for (const sensors::ServoSample& x : s.servo) loam.AddServo(x);
    for (const sensors::LidarScan& x : s.scans) loam.AddScan(x);
    loam.TakePoses();
  }
  loam.Finish();
  const double cpu_s = ThreadCpuSeconds() - cpu_start;
  const double peak_mb = PeakRssMb();
  const auto per_s = [&](double s) { return 1e3 * s / rec.sim_s; };
  nlohmann::json j = {
      {"scenario", run.scenario.file},
      {"sensor_time_s", rec.sim_s},
      {"cpu_s", cpu_s},
      {"cpu_ms_per_sensor_s", per_s(cpu_s)},
      {"realtime_factor", rec.sim_s / cpu_s},
      {"features_ms_per_sensor_s", per_s(clock.total_s(slam::SlamStage::kFeatures))},
      {"odometry_ms_per_sensor_s", per_s(clock.total_s(slam::SlamStage::kOdometry))},
      {"mapping_ms_per_sensor_s", per_s(clock.total_s(slam::SlamStage::kMapping))},
      {"peak_rss_mb", peak_mb},
      {"rss_before_slam_mb", rss_before_mb},
      {"sweeps", loam.stats().sweeps},
      {"map_points", loam.mapping().edge_map().size() + loam.mapping().plane_map().size()}};
  if (json) {
    std::printf("%s\n", j.dump().c_str());
    return kExitOk;
  }
  std::printf(
      "nodlab bench slam: LOAM + IMU compensator on %s, %.1f s of sensor data, one thread\n",
      run.scenario.file.c_str(), rec.sim_s);
  std::printf("  %-40s %10.2f\n", "CPU per sensor second [ms]", per_s(cpu_s));
  std::printf("  %-40s %10.2f\n", "  features (assembly, eq. 1)",
              j["features_ms_per_sensor_s"].get<double>());
  std::printf("  %-40s %10.2f\n", "  odometry", j["odometry_ms_per_sensor_s"].get<double>());
  std::printf("  %-40s %10.2f\n", "  mapping", j["mapping_ms_per_sensor_s"].get<double>());
  std::printf("  %-40s %10.1f\n", "real-time factor", rec.sim_s / cpu_s);
  std::printf("  %-40s %10.1f\n", "peak RSS of the process [MB]", peak_mb);
  std::printf("  %-40s %10.1f\n", "  of which before SLAM (sim, stream) [MB]", rss_before_mb);
  std::printf("  %-40s %10zu\n", "map points", j["map_points"].get<size_t>());
  return kExitOk;
}

}  // namespace nodlab::cli
