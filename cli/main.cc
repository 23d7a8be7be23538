// nodlab: the command-line front end. Each subcommand lives in its own file; this one only
// declares the interface and maps errors to exit codes.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/bench_command.h"
#include "cli/map_accuracy.h"
#include "cli/metrics_command.h"
#include "cli/prepared_run.h"
#include "cli/replay_command.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/scan_command.h"
#include "metrics/trajectory_error.h"
#include "scenarios/scenario.h"

namespace {

using nodlab::cli::kExitBadInput;
using nodlab::cli::kExitInternal;

// A seed is a whole number that fits 64 bits: CLI11 alone would wrap "-5" round and saturate
// an overlong one, each a different run from the one asked for, silently.
CLI::Validator Seed() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        uint64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
          return "'" + text + "' is not a whole number from 0 to 18446744073709551615";
        }
        return "";
      },
      "SEED");
}

// A finite number within +-limit: NaN passes any range check, and a pose at 1e300 m aborts the
// ray caster.
CLI::Validator FiniteWithin(double limit) {
  return CLI::Validator(
      [limit](std::string& text) -> std::string {
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
            !std::isfinite(value) || std::abs(value) > limit) {
          return "'" + text + "' is not a finite number within +-" + CLI::detail::to_string(limit);
        }
        return "";
      },
      "NUMBER");
}

// The word where a command was expected that names none ("nodlab bogus"), which CLI11 reports
// only as a missing subcommand.
std::optional<std::string> UnknownCommand(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return std::nullopt;
    const auto subs = at->get_subcommands([&](CLI::App* sub) { return sub->check_name(word); });
    if (subs.empty()) {
      if (at->get_require_subcommand_min() > 0) return word;
      return std::nullopt;
    }
    at = subs.front();
  }
  return std::nullopt;
}

void AddRun(CLI::App& app, nodlab::cli::RunOptions& run, int& result) {
  CLI::App* cmd = app.add_subcommand(
      "run", "Fly a scenario and write scenario.yaml, ground_truth.tum, flight.json, metrics.json");
  cmd->add_option("scenario", run.scenario_path,
                  "scenario YAML file (default: scenarios/indoor_loop.yaml)");
  cmd->add_option("--out", run.out_dir, "output folder (default: runs/<scenario name>)");
  cmd->add_option("--seed", run.seed, "override the scenario's seed")->check(Seed());
  cmd->add_option("--speed", run.speed_mps, "override mission.speed_mps [m/s]");
  cmd->add_option("--turn-rate", run.turn_rate_radps, "override mission.turn_rate_radps [rad/s]");
  cmd->add_flag("--export", run.export_sensors,
                "also write DIR/export/: raw sweeps, IMU and encoder streams, true LiDAR poses "
                "(output.export=true)");
  cmd->add_flag("--record", run.record_sensors,
                "also write DIR/sensors.nlog: the sensor log `nodlab replay` runs the SLAM on "
                "(output.record=true)");
  cmd->add_option("--set", run.overrides,
                  "override any scenario key by its dotted path, KEY=VALUE (repeatable); "
                  "`nodlab keys` lists them")
      ->type_size(1)
      ->allow_extra_args(false)
      ->take_all();
  cmd->callback([&] { result = nodlab::cli::RunScenario(run); });
}

void AddReplay(CLI::App& app, nodlab::cli::ReplayOptions& replay, int& result) {
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Run the SLAM again on a recorded sensor log (run --record's sensors.nlog) and score it");
  cmd->add_option("log", replay.log_path, "sensor log (.nlog)")->required();
  cmd->add_option("--out", replay.out_dir, "output folder (default: replay/ beside the log)");
  cmd->add_option("--truth", replay.truth_path,
                  "ground-truth TUM file to score against (default: ground_truth.tum beside the "
                  "log, if there)");
  cmd->add_option("--set", replay.overrides,
                  "override a slam.*, output.octomap_*, gate.* or environment key, KEY=VALUE "
                  "(repeatable); the sensors and the flight are the log's")
      ->type_size(1)
      ->allow_extra_args(false)
      ->take_all();
  cmd->callback([&] { result = nodlab::cli::ReplayLog(replay); });
}

struct BenchOptions {
  std::string scenario;
  std::string log;
  bool json = false;
  double duration_s = 30.0;
  int repeats = 1;
};

void AddBench(CLI::App& app, BenchOptions& options, int& result) {
  CLI::App* bench = app.add_subcommand("bench", "Measure figures of merit");
  bench->require_subcommand(1);
  CLI::App* sim = bench->add_subcommand(
      "sim", "Physics + controller real-time factor on the default mission, one core");
  sim->add_option("--scenario", options.scenario,
                  "scenario to fly (default: scenarios/indoor_loop.yaml)");
  sim->add_flag("--json", options.json,
                "print one JSON object (key realtime_factor) instead of a table");
  sim->callback([&] { result = nodlab::cli::BenchSim(options.scenario, options.json); });
  CLI::App* rays = bench->add_subcommand(
      "rays",
      "LiDAR rays per CPU second on the indoor mission, per-ray pose interpolation included");
  rays->add_option("--scenario", options.scenario,
                   "scenario to fly (default: scenarios/indoor_loop.yaml)");
  rays->add_option("--duration", options.duration_s, "seconds of the mission to scan (default 30)")
      ->check(FiniteWithin(1e6) & CLI::Range(0.001, 1e6));
  rays->add_flag("--json", options.json, "print one JSON object (key rays_per_s)");
  CLI::App* slam = bench->add_subcommand(
      "slam", "SLAM core CPU per second of sensor data, by stage, and peak memory, one thread");
  slam->add_option(
      "--scenario", options.scenario,
      "scenario whose sensor stream is recorded (default: scenarios/indoor_loop.yaml)");
  slam->add_flag("--json", options.json,
                 "print one JSON object (cpu_ms_per_sensor_s, realtime_factor, peak_rss_mb)");
  slam->add_option("--repeat", options.repeats,
                   "passes over the recorded stream; the fastest is reported, with the median "
                   "(default 1)")
      ->check(CLI::Range(1, 1000));
  slam->add_option("--log", options.log,
                   "time the core on a sensor log (run --record's sensors.nlog) instead, with the "
                   "settings it was recorded with");
  slam->callback([&] {
    result = nodlab::cli::BenchSlam(options.scenario, options.log, options.json, options.repeats);
  });
  rays->callback(
      [&] { result = nodlab::cli::BenchRays(options.scenario, options.duration_s, options.json); });
}

void AddScan(CLI::App& app, nodlab::cli::ScanOptions& scan, int& result) {
  CLI::App* cmd = app.add_subcommand(
      "scan", "Print one UTM-30LX scan of a world from a pose: step angle_rad range_m intensity");
  cmd->add_option("world", scan.world, "MJCF world file")->required();
  cmd->add_option("--lidar-pose", scan.lidar_pose,
                  "optical centre X Y Z [m] ROLL PITCH YAW [rad], R = Rz(yaw) Ry(pitch) Rx(roll)")
      ->required()
      ->check(FiniteWithin(1e5));
  cmd->add_flag("--no-noise", scan.no_noise, "no range noise (quantisation to 1 mm stays)");
  cmd->add_option("--seed", scan.seed, "noise seed")->check(Seed());
  cmd->callback([&] { result = nodlab::cli::ScanWorld(scan); });
}

void AddMetrics(CLI::App& app, nodlab::cli::MetricsOptions& options, int& result) {
  CLI::App* cmd = app.add_subcommand(
      "metrics", "Score an estimate against a ground truth (TUM files): drift, ATE, RPE");
  cmd->add_option("ground_truth", options.ground_truth_path, "ground-truth TUM file")->required();
  cmd->add_option("estimate", options.estimate_path, "estimated TUM file")->required();
  cmd->add_option("--environment", options.environment,
                  "indoor (1% drift target, default) or outdoor (2.5%)");
  cmd->add_flag("--json", options.json,
                "print one JSON object, the trajectory keys of a run's metrics.json");
  cmd->add_flag("--gate", options.gate, "exit with code 4 when the drift misses its target");
  cmd->callback([&] { result = nodlab::cli::ScoreTrajectories(options); });
}

void AddReport(CLI::App& app, nodlab::cli::ReportOptions& report, int& result) {
  CLI::App* cmd = app.add_subcommand(
      "report", "Write a finished run's drift report (report.html) from the files in its folder");
  cmd->add_option("dir", report.run_dir, "the run's output folder")->required();
  cmd->add_option("--out", report.out_file, "report file (default: DIR/report.html)");
  cmd->callback([&] { result = nodlab::cli::ReportRun(report); });
}

// Hidden: the maps of a finished run against the true geometry of its world.
void AddMapAccuracy(CLI::App& app, std::string& run_dir, int& result) {
  CLI::App* cmd = app.add_subcommand("map-accuracy", "Score a run's map.pcd and map.bt");
  cmd->group("");
  cmd->add_option("run_dir", run_dir, "output folder of a `nodlab run`")->required();
  cmd->callback([&] { result = nodlab::cli::PrintMapAccuracy(run_dir); });
}

void AddKeys(CLI::App& app, int& result) {
  CLI::App* keys = app.add_subcommand("keys", "List every scenario key with type, range, default");
  keys->callback([&] {
    std::fputs(nodlab::scenario::ScenarioKeyReference().c_str(), stdout);
    result = 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"nodlab: a deterministic simulation and HIL testbed for a nodding-LiDAR UAV"};
  app.require_subcommand(1);
  int result = 0;
  nodlab::cli::RunOptions run;
  AddRun(app, run, result);
  nodlab::cli::ReplayOptions replay;
  AddReplay(app, replay, result);
  BenchOptions bench;
  AddBench(app, bench, result);
  nodlab::cli::ScanOptions scan;
  AddScan(app, scan, result);
  nodlab::cli::MetricsOptions metrics;
  AddMetrics(app, metrics, result);
  nodlab::cli::ReportOptions report;
  AddReport(app, report, result);
  AddKeys(app, result);
  std::string map_run_dir;
  AddMapAccuracy(app, map_run_dir, result);
  if (const auto unknown = UnknownCommand(app, argc, argv)) {
    std::fprintf(stderr, "nodlab: unknown command '%s' (see --help)\n", unknown->c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help asked for is a success; any other parse error is bad input, in one line.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "nodlab: %s (see --help)\n", e.what());
    return kExitBadInput;
  } catch (const nodlab::cli::InputError& e) {
    std::fprintf(stderr, "nodlab: %s\n", e.what());
    return kExitBadInput;
  } catch (const nodlab::metrics::TrajectoryError& e) {
    std::fprintf(stderr, "nodlab: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nodlab: %s\n", e.what());
    return kExitInternal;
  }
  return result;
}
