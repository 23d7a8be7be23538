// `nodlab bench slam`: the SLAM core's cost. The default mission's sensor stream is generated
// once (or read from a sensor log) and kept in memory; then LOAM alone runs over it on one
// thread, timed by thread CPU time through the core's stage hook (the core reads no clock).
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/bench_command.h"
#include "cli/cpu_time.h"
#include "cli/log_batches.h"
#include "cli/peak_memory.h"
#include "cli/prepared_run.h"
#include "io/sensor_log_reader.h"
#include "sensors/lidar_mount.h"
#include "sensors/sensor_rig.h"
#include "slam/loam.h"

namespace nodlab::cli {
namespace {

// Times odometry and mapping; the features stage is what the pass's total leaves. It opens once
// per scan, and each clock read is a system call (about 3 us on the virtual machine it was
// measured on): timing it would be a tenth of its own figure.
class StageClock : public slam::StageObserver {
 public:
  void Begin(slam::SlamStage stage) override {
    if (stage != slam::SlamStage::kFeatures) start_[Index(stage)] = ThreadCpuSeconds();
  }
  void End(slam::SlamStage stage) override {
    if (stage == slam::SlamStage::kFeatures) return;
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

// The stream to time, with the SLAM settings and the mount it goes with.
struct Source {
  std::string name;
  Recording rec;
  slam::SlamConfig config;
  sensors::LidarMount mount;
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

// One pass of the core over the recording, timed.
struct Pass {
  double cpu_s = 0.0;
  std::array<double, slam::kSlamStageCount> stage_s{};
  int sweeps = 0;
  size_t map_points = 0;
  std::vector<slam::PoseEstimate> poses;
};

Pass TimePass(const Recording& rec, const slam::SlamConfig& config,
              const sensors::LidarMount& mount) {
  slam::Loam loam(config, mount, rec.start);
  StageClock clock;
  loam.set_stage_observer(&clock);
  Pass pass;
  const double cpu_start = ThreadCpuSeconds();
  for (const sensors::SensorStreams& s : rec.per_step) {
    for (const sensors::ImuSample& x : s.imu) loam.AddImu(x);
    for (const sensors::ServoSample& x : s.servo) loam.AddServo(x);
    for (const sensors::LidarScan& x : s.scans) loam.AddScan(x);
    std::vector<slam::PoseEstimate> poses = loam.TakePoses();
    pass.poses.insert(pass.poses.end(), poses.begin(), poses.end());
  }
  loam.Finish();
  pass.cpu_s = ThreadCpuSeconds() - cpu_start;
  for (int k = 0; k < slam::kSlamStageCount; ++k) {
    pass.stage_s[k] = clock.total_s(static_cast<slam::SlamStage>(k));
  }
  const auto features = static_cast<int>(slam::SlamStage::kFeatures);
  pass.stage_s[features] = pass.cpu_s;
  for (int k = 0; k < slam::kSlamStageCount; ++k) {
    if (k != features) pass.stage_s[features] -= pass.stage_s[k];
  }
  pass.sweeps = loam.stats().sweeps;
  pass.map_points = loam.mapping().edge_map().size() + loam.mapping().plane_map().size();
  return pass;
}

Source FromScenario(const std::string& scenario_path) {
  PreparedRun run = PrepareRun(scenario_path, {});
  Source src;
  src.name = run.scenario.file;
  src.rec = Record(run);
  src.mount = sensors::MountFromModel(run.simulation->model(), run.simulation->vehicle());
  src.config = scenario::ResolvedSlamConfig(run.scenario);
  return src;
}

// A recorded flight: its own settings and mount. A log cut short is timed up to the cut.
Source FromLog(const std::string& log_path) {
  Source src;
  src.name = log_path;
  std::unique_ptr<io::SensorLogReader> reader;
  try {
    reader = std::make_unique<io::SensorLogReader>(log_path);
    const io::SensorLogHeader& header = reader->header();
    bool world_here = false;
    src.config = scenario::ResolvedSlamConfig(scenario::LoadRecordedScenario(
        header.scenario_yaml, log_path + " (its scenario)", {}, &world_here));
    src.mount = header.mount;
    src.rec.start = header.T_world_body_start;
  } catch (const io::SensorLogError& e) {
    throw InputError(e.what());
  } catch (const scenario::ConfigError& e) {
    throw InputError(e.what());
  }
  LogBatcher batches;
  sensors::SensorStreams done;
  double last_t_s = reader->header().t_start_s;
  try {
    while (const std::optional<io::SensorRecord> record = reader->Next()) {
      last_t_s = std::max(last_t_s, io::SampleTime(*record));
      if (batches.Add(*record, &done)) src.rec.per_step.push_back(std::move(done));
    }
  } catch (const io::SensorLogError& e) {
    if (!e.truncated()) throw InputError(e.what());
    std::fprintf(stderr, "nodlab bench slam: %s: timing what comes before it\n", e.what());
  }
  src.rec.per_step.push_back(batches.Flush());
  src.rec.sim_s = last_t_s - reader->header().t_start_s;
  return src;
}

bool SamePoses(const std::vector<slam::PoseEstimate>& a, const std::vector<slam::PoseEstimate>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].t_s != b[i].t_s || a[i].T_world_body.matrix() != b[i].T_world_body.matrix())
      return false;
  }
  return true;
}

}  // namespace

int BenchSlam(const std::string& scenario_path, const std::string& log_path, bool json,
              int repeats) {
  if (!scenario_path.empty() && !log_path.empty()) {
    throw InputError("--scenario and --log: the stream comes from one of them");
  }
  const Source src = log_path.empty() ? FromScenario(scenario_path) : FromLog(log_path);
  const Recording& rec = src.rec;
  const sensors::LidarMount& mount = src.mount;
  const double rss_before_mb = PeakRssMb();
  // One thread by definition: the lockstep mode, whatever the scenario asks for.
  slam::SlamConfig config = src.config;
  config.threaded_mapping = false;
  // On a shared machine one pass is one draw of its load: the fastest of several is the cost
  // nearest the work itself, the median says how noisy the draws were.
  std::vector<Pass> passes;
  bool deterministic = true;
  for (int i = 0; i < repeats; ++i) {
    passes.push_back(TimePass(rec, config, mount));
    deterministic = deterministic && SamePoses(passes.front().poses, passes.back().poses);
    if (i > 0) passes.back().poses.clear();  // compared: only the first pass's are kept
  }
  std::vector<double> cpu_s;
  for (const Pass& p : passes) cpu_s.push_back(p.cpu_s);
  std::sort(cpu_s.begin(), cpu_s.end());
  const Pass& best = *std::min_element(
      passes.begin(), passes.end(), [](const Pass& a, const Pass& b) { return a.cpu_s < b.cpu_s; });
  const double peak_mb = PeakRssMb();
  const auto per_s = [&](double s) { return 1e3 * s / rec.sim_s; };
  const auto stage = [&](slam::SlamStage k) { return per_s(best.stage_s[static_cast<int>(k)]); };
  nlohmann::json j = {{"scenario", src.name},
                      {"sensor_time_s", rec.sim_s},
                      {"repeats", repeats},
                      {"cpu_s", best.cpu_s},
                      {"cpu_ms_per_sensor_s", per_s(best.cpu_s)},
                      {"cpu_ms_per_sensor_s_median", per_s(cpu_s[cpu_s.size() / 2])},
                      {"realtime_factor", rec.sim_s / best.cpu_s},
                      {"features_ms_per_sensor_s", stage(slam::SlamStage::kFeatures)},
                      {"odometry_ms_per_sensor_s", stage(slam::SlamStage::kOdometry)},
                      {"mapping_ms_per_sensor_s", stage(slam::SlamStage::kMapping)},
                      {"peak_rss_mb", peak_mb},
                      {"rss_before_slam_mb", rss_before_mb},
                      {"passes_identical", deterministic},
                      {"sweeps", best.sweeps},
                      {"map_points", best.map_points}};
  if (json) {
    std::printf("%s\n", j.dump().c_str());
    return kExitOk;
  }
  std::printf(
      "nodlab bench slam: LOAM + IMU compensator on %s, %.1f s of sensor data, one thread, "
      "fastest of %d\n",
      src.name.c_str(), rec.sim_s, repeats);
  std::printf("  %-40s %10.2f\n", "CPU per sensor second [ms]", per_s(best.cpu_s));
  std::printf("  %-40s %10.2f\n", "  median of the passes",
              j["cpu_ms_per_sensor_s_median"].get<double>());
  std::printf("  %-40s %10.2f\n", "  features and the rest (assembly, eq. 1)",
              j["features_ms_per_sensor_s"].get<double>());
  std::printf("  %-40s %10.2f\n", "  odometry", j["odometry_ms_per_sensor_s"].get<double>());
  std::printf("  %-40s %10.2f\n", "  mapping", j["mapping_ms_per_sensor_s"].get<double>());
  std::printf("  %-40s %10.1f\n", "real-time factor", rec.sim_s / best.cpu_s);
  std::printf("  %-40s %10.1f\n", "peak RSS of the process [MB]", peak_mb);
  std::printf("  %-40s %10.1f\n", "  of which before SLAM (sim, stream) [MB]", rss_before_mb);
  std::printf("  %-40s %10zu\n", "map points", best.map_points);
  std::printf("  %-40s %10s\n", "passes gave identical poses", deterministic ? "yes" : "NO");
  return kExitOk;
}

}  // namespace nodlab::cli
