#include "cli/run_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/interrupt_watch.h"
#include "cli/output_folder.h"
#include "cli/peak_memory.h"
#include "cli/prepared_run.h"
#include "cli/report_command.h"
#include "cli/run_gate.h"
#include "cli/run_scoring.h"
#include "cli/slam_session.h"
#include "metrics/tum_trajectory.h"

namespace nodlab::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string Number(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

// The live line on a terminal: sim time and real-time factor. Silent when stderr is not a tty.
class ProgressLine {
 public:
  ProgressLine() : enabled_(isatty(STDERR_FILENO)), start_(Clock::now()), last_(start_) {}
  void Update(double sim_s) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r  sim %7.1f s   %6.0fx real time ", sim_s, sim_s / wall);
    std::fflush(stderr);
  }
  void Finish() {
    if (enabled_) std::fprintf(stderr, "\r%50s\r", "");
  }

 private:
  bool enabled_;
  Clock::time_point start_, last_;
};

// Sim-time figures only, so the file is as deterministic as the flight itself.
nlohmann::json FlightJson(const sim::Simulation& sim, int interrupted_by) {
  const sim::FlightStats& st = sim.stats();
  nlohmann::json j = {
      {"status", sim::FlightStatusName(sim.status())},
      {"sim_time_s", sim.time_s()},
      {"planned_path_length_m", sim.trajectory().route_length_m()},
      {"path_length_m", st.path_length_m},
      {"max_speed_mps", st.max_speed_mps},
      {"max_turn_rate_radps", st.max_turn_rate_radps},
      {"max_tracking_error_m", st.max_tracking_error_m},
      {"landing_error_m", st.landing_error_m},
  };
  if (interrupted_by != 0) j["interrupted_by"] = SignalName(interrupted_by);
  if (sim.crash()) {
    const sim::Contact& c = *sim.crash();
    j["crash"] = {{"t_s", sim.time_s()},
                  {"vehicle_geom", c.vehicle_geom},
                  {"world_geom", c.world_geom},
                  {"position_m", {c.position_m.x(), c.position_m.y(), c.position_m.z()}}};
  }
  return j;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

std::string FailureLine(const sim::Simulation& sim, int interrupted_by) {
  char line[512];
  if (interrupted_by != 0) {
    std::snprintf(line, sizeof(line), "interrupted by %s at t=%.3f s", SignalName(interrupted_by),
                  sim.time_s());
  } else if (sim.crash()) {
    const sim::Contact& c = *sim.crash();
    std::snprintf(line, sizeof(line), "crash at t=%.3f s: %s hit '%s' at (%.2f, %.2f, %.2f)",
                  sim.time_s(), c.vehicle_geom.c_str(), c.world_geom.c_str(), c.position_m.x(),
                  c.position_m.y(), c.position_m.z());
  } else {
    std::snprintf(line, sizeof(line), "the vehicle had not landed at t=%.3f s (%.1f s planned)",
                  sim.time_s(), sim.trajectory().duration_s());
  }
  return line;
}

}  // namespace

std::vector<std::string> CollectOverrides(const RunOptions& options) {
  std::vector<std::string> overrides;
  if (options.seed) overrides.push_back("seed=" + std::to_string(*options.seed));
  if (options.speed_mps) overrides.push_back("mission.speed_mps=" + Number(*options.speed_mps));
  if (options.turn_rate_radps) {
    overrides.push_back("mission.turn_rate_radps=" + Number(*options.turn_rate_radps));
  }
  if (options.export_sensors) overrides.push_back("output.export=true");
  if (options.record_sensors) overrides.push_back("output.record=true");
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  return overrides;
}

int RunScenario(const RunOptions& options) {
  PreparedRun run = PrepareRun(options.scenario_path, CollectOverrides(options));
  const std::string& path = run.scenario.file;
  if (run.scenario.output.export_sensors && !run.scenario.slam_enabled) {
    throw InputError(scenario::OriginOf(run.scenario, "output.export") +
                     ": output.export: the export holds the SLAM's sweeps: needs slam.enabled");
  }
  if (run.scenario.output.record_sensors && !run.scenario.slam_enabled) {
    throw InputError(scenario::OriginOf(run.scenario, "output.record") +
                     ": output.record: the log holds what the SLAM is given: needs slam.enabled");
  }
  const fs::path out = options.out_dir.empty() ? fs::path("runs") / fs::path(path).stem()
                                               : fs::path(options.out_dir);
  PrepareOutputFolder(out);
  WriteText(out / "scenario.yaml", scenario::ScenarioToYaml(run.scenario));

  sim::Simulation& sim = *run.simulation;
  metrics::TumWriter ground_truth((out / "ground_truth.tum").string());
  const int64_t decimation = static_cast<int64_t>(
      std::llround(1.0 / (run.scenario.output.ground_truth_rate_hz * sim.model()->opt.timestep)));
  ProgressLine progress;
  const Clock::time_point start = Clock::now();
  auto record = [&] {
    const sim::BodyPose pose = sim.body_pose();
    ground_truth.Write(sim.time_s(), pose.p_world_m, pose.q_world_body);
  };
  record();
  std::unique_ptr<SlamSession> slam;
  if (run.scenario.slam_enabled) slam = std::make_unique<SlamSession>(run.scenario, sim, out);
  const InterruptWatch interrupt;
  while (sim.running() && interrupt.received() == 0) {
    sim.Step();
    if (sim.step_count() % decimation == 0) record();
    if (slam) slam->Observe(sim);
    progress.Update(sim.time_s());
  }
  // Read once, here: a signal while the files are written lets them finish. One that came on
  // the step the flight ended found nothing left to stop: the flight stands as it ended.
  const int interrupted_by = sim.running() ? interrupt.received() : 0;
  progress.Finish();
  ground_truth.Close();
  if (slam) slam->Finish(out.string());
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  WriteText(out / "flight.json", FlightJson(sim, interrupted_by).dump(2) + "\n");
  // Wall-clock figures differ from run to run: kept apart from the byte-identical files.
  const nlohmann::json timing = {{"wall_time_s", wall_s},
                                 {"realtime_factor", wall_s > 0 ? sim.time_s() / wall_s : 0.0}};
  WriteText(out / "timing.json", timing.dump(2) + "\n");
  FinishedRun finished;
  finished.out_dir = out.string();
  finished.environment = run.scenario.environment;
  finished.slam_ran = slam != nullptr;
  finished.world = run.world.get();
  finished.landed = sim.status() == sim::FlightStatus::kLanded;
  finished.cost = {sim.time_s(), wall_s, wall_s > 0 ? sim.time_s() / wall_s : 0.0,
                   slam ? std::optional<double>(slam->slam_cpu_s()) : std::nullopt, PeakRssMb()};
  std::string why_unscored;
  const metrics::RunMetrics scored = ScoreRun(finished, &why_unscored);
  WriteMetricsJson((out / "metrics.json").string(), scored);

  const sim::FlightStats& st = sim.stats();
  std::printf("%s: %s after %.1f s sim (%.0fx real time)\n", run.scenario.file.c_str(),
              sim::FlightStatusName(sim.status()), sim.time_s(), sim.time_s() / wall_s);
  std::printf("  flown %.1f m (planned %.1f m), max speed %.2f m/s, max turn rate %.2f rad/s\n",
              st.path_length_m, sim.trajectory().route_length_m(), st.max_speed_mps,
              st.max_turn_rate_radps);
  std::printf("  max tracking error %.3f m, landed %.3f m from the take-off point\n",
              st.max_tracking_error_m, st.landing_error_m);
  if (slam) std::printf("  %s\n", slam->feed().SummaryLine().c_str());
  PrintScore(scored, why_unscored);
  std::printf(
      "  wrote %s/{scenario.yaml,ground_truth.tum,flight.json,timing.json,metrics.json%s%s%s}\n",
      out.string().c_str(),
      !slam                                            ? ""
      : run.scenario.output.octomap_resolution_m > 0.0 ? ",estimate.tum,slam.json,map.pcd,map.bt"
                                                       : ",estimate.tum,slam.json,map.pcd",
      slam && slam->recording() ? ",sensors.nlog" : "",
      slam && slam->exported_sweeps() >= 0 ? ",export/" : "");
  // The report draws what was scored; failing to draw it must not hide the run's own outcome.
  try {
    WriteRunReport(out.string(), (out / "report.html").string(), run.world.get());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nodlab run: no report.html: %s\n", e.what());
  }
  if (sim.status() != sim::FlightStatus::kLanded) {
    std::fprintf(stderr, "nodlab run: %s; kept what was recorded in %s\n",
                 FailureLine(sim, interrupted_by).c_str(), out.string().c_str());
    // As a shell reports a process the signal ended.
    return interrupted_by != 0 ? 128 + interrupted_by : kExitRunFailed;
  }
  return CheckGate("nodlab run", run.scenario.gate, scored);
}

}  // namespace nodlab::cli
