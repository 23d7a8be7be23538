#include "cli/replay_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli/interrupt_watch.h"
#include "cli/log_batches.h"
#include "cli/output_folder.h"
#include "cli/peak_memory.h"
#include "cli/prepared_run.h"
#include "cli/report_command.h"
#include "cli/run_gate.h"
#include "cli/run_scoring.h"
#include "cli/slam_feed.h"
#include "io/atomic_file.h"
#include "io/sensor_log_reader.h"
#include "sim/sim_error.h"
#include "sim/world_model.h"

namespace nodlab::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The samples of a log, or of the part of it replayed, counted.
struct LogSurvey {
  int64_t imu = 0, servo = 0, scans = 0;
  double last_t_s = -INFINITY;
  // Where a recording cut short stops: every record before it is whole and is replayed.
  std::optional<std::string> cut;
  uint64_t cut_offset = 0;

  void Count(const io::SensorRecord& record) {
    const size_t kind = record.index();
    (kind == 0 ? imu : kind == 1 ? servo : scans) += 1;
    last_t_s = std::max(last_t_s, io::SampleTime(record));
  }
};

std::unique_ptr<io::SensorLogReader> OpenLog(const std::string& path) {
  try {
    return std::make_unique<io::SensorLogReader>(path);
  } catch (const io::SensorLogError& e) {
    throw InputError(e.what());
  }
}

// Reads the whole log once before anything is written, its header into *header: a corrupt
// record anywhere is bad input; a file that stops early is replayed up to where it stops.
LogSurvey SurveyLog(const std::string& path, io::SensorLogHeader* header) {
  LogSurvey survey;
  std::unique_ptr<io::SensorLogReader> reader = OpenLog(path);
  *header = reader->header();
  try {
    while (const std::optional<io::SensorRecord> record = reader->Next()) {
      survey.Count(*record);
    }
  } catch (const io::SensorLogError& e) {
    if (!e.truncated()) throw InputError(e.what());
    survey.cut = e.what();
    survey.cut_offset = e.offset();
  }
  if (survey.scans == 0) throw InputError(path + ": no scan to replay");
  return survey;
}

// The sensors, the flight and the world were recorded; only what acts on the recorded data
// can change.
void CheckOverrides(const std::vector<std::string>& overrides) {
  const auto allowed = [](const std::string& key) {
    if (key == "slam.enabled") return false;
    for (const char* prefix : {"slam.", "output.octomap_", "gate.", "environment"}) {
      if (key.rfind(prefix, 0) == 0) return true;
    }
    return false;
  };
  for (const std::string& assignment : overrides) {
    const std::string key = assignment.substr(0, assignment.find('='));
    if (allowed(key)) continue;
    throw InputError("--set " + key +
                     ": the log fixes the sensors and the flight; a replay takes slam.* (but "
                     "slam.enabled), output.octomap_*, gate.* and environment");
  }
}

// PrepareOutputFolder clears the names a run writes, sensors.nlog and ground_truth.tum among
// them: the folder of the log or of its truth would lose them.
void CheckOutFolder(const fs::path& out, const std::vector<fs::path>& inputs) {
  std::error_code error;
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    if (fs::equivalent(out, fs::absolute(input).parent_path(), error)) {
      throw InputError("--out " + out.string() + ": holds " + input.string() +
                       ", which the replay reads: choose another folder");
    }
  }
}

struct Replayed {
  LogSurvey fed;  // what the core was given
  int interrupted_by = 0;
};

// Feeds the log's samples to the core in their recorded order and batches (LogBatcher), until
// the end, the cut, or a signal.
Replayed Replay(const std::string& path, const LogSurvey& survey, SlamFeed* feed) {
  std::unique_ptr<io::SensorLogReader> reader = OpenLog(path);
  const InterruptWatch interrupt;
  Replayed replayed;
  LogBatcher batches;
  sensors::SensorStreams done;
  while (interrupt.received() == 0 && !(survey.cut && reader->offset() >= survey.cut_offset)) {
    const std::optional<io::SensorRecord> record = reader->Next();
    if (!record) break;
    replayed.fed.Count(*record);
    if (batches.Add(*record, &done)) feed->Add(done);
  }
  feed->Add(batches.Flush());
  replayed.interrupted_by = interrupt.received();
  return replayed;
}

void PrintSurvey(const std::string& path, const LogSurvey& survey, double span_s, double wall_s) {
  std::printf(
      "%s: replayed %.1f s of sensor data (%lld scans, %lld IMU and %lld encoder samples) in "
      "%.1f s (%.0fx real time)\n",
      path.c_str(), span_s, static_cast<long long>(survey.scans),
      static_cast<long long>(survey.imu), static_cast<long long>(survey.servo), wall_s,
      wall_s > 0 ? span_s / wall_s : 0.0);
}

// What the replay reads and where it writes, checked before anything is written.
struct ReplayPlan {
  LogSurvey survey;
  io::SensorLogHeader header;
  scenario::Scenario scenario;
  bool world_here = false;
  fs::path truth;  // empty: none
  fs::path out;
};

ReplayPlan PlanReplay(const ReplayOptions& options) {
  CheckOverrides(options.overrides);
  ReplayPlan plan;
  plan.survey = SurveyLog(options.log_path, &plan.header);
  try {
    plan.scenario = scenario::LoadRecordedScenario(plan.header.scenario_yaml,
                                                   options.log_path + " (its scenario)",
                                                   options.overrides, &plan.world_here);
  } catch (const scenario::ConfigError& e) {
    throw InputError(e.what());
  }
  // The replay records and exports nothing: its scenario.yaml says so.
  plan.scenario.output.record_sensors = false;
  plan.scenario.output.export_sensors = false;
  const fs::path log_dir = fs::absolute(options.log_path).parent_path();
  plan.truth = options.truth_path;
  if (plan.truth.empty() && fs::is_regular_file(log_dir / "ground_truth.tum")) {
    plan.truth = log_dir / "ground_truth.tum";
  }
  if (!plan.truth.empty() && !fs::is_regular_file(plan.truth)) {
    throw InputError("--truth " + plan.truth.string() + ": no such file");
  }
  plan.out = options.out_dir.empty() ? log_dir / "replay" : fs::path(options.out_dir);
  CheckOutFolder(plan.out, {options.log_path, plan.truth});
  return plan;
}

// metrics.json, the summary lines and the report, as `nodlab run` gives them.
metrics::RunMetrics ScoreReplay(const ReplayPlan& plan, const SlamFeed& feed,
                                const sim::WorldModel* world, bool complete, double span_s,
                                double wall_s) {
  FinishedRun finished;
  finished.out_dir = plan.out.string();
  finished.environment = plan.scenario.environment;
  finished.slam_ran = true;
  finished.world = world;
  finished.landed = complete;
  finished.cost = {span_s, wall_s, wall_s > 0 ? span_s / wall_s : 0.0, feed.slam_cpu_s(),
                   PeakRssMb()};
  std::string why_unscored;
  const metrics::RunMetrics scored = ScoreRun(finished, &why_unscored);
  WriteMetricsJson((plan.out / "metrics.json").string(), scored);
  std::printf("  %s\n", feed.SummaryLine().c_str());
  if (plan.truth.empty()) {
    why_unscored = "no ground truth (--truth FILE, or ground_truth.tum beside the log)";
  } else if (!complete) {
    why_unscored = "the log was not replayed to its end";
  }
  PrintScore(scored, why_unscored);
  return scored;
}

void WriteReport(const ReplayPlan& plan, const sim::WorldModel* world) {
  if (plan.truth.empty()) return;
  if (!plan.world_here) {
    std::printf("  no report.html: the recorded world %s is not on this machine\n",
                plan.scenario.world.c_str());
    return;
  }
  if (!world) return;  // it did not load: said when it was loaded
  try {
    WriteRunReport(plan.out.string(), (plan.out / "report.html").string(), world);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nodlab replay: no report.html: %s\n", e.what());
  }
}

}  // namespace

int ReplayLog(const ReplayOptions& options) {
  const ReplayPlan plan = PlanReplay(options);
  PrepareOutputFolder(plan.out);
  // The recorded world, for the map scores and the report, when it is on this machine and loads;
  // the SLAM needs none.
  std::unique_ptr<sim::WorldModel> world;
  try {
    if (plan.world_here)
      world = std::make_unique<sim::WorldModel>(scenario::LoadWorld(plan.scenario));
  } catch (const sim::SimError& e) {
    std::fprintf(stderr, "nodlab replay: maps not scored, no report.html: %s: %s\n",
                 plan.scenario.world.c_str(), e.what());
  }
  io::WriteFileAtomically((plan.out / "scenario.yaml").string(),
                          scenario::ScenarioToYaml(plan.scenario));
  if (!plan.truth.empty()) {
    fs::copy_file(plan.truth, plan.out / "ground_truth.tum", fs::copy_options::overwrite_existing);
  }

  const Clock::time_point start = Clock::now();
  SlamFeed feed(plan.scenario, plan.header.mount, plan.header.t_start_s,
                plan.header.T_world_body_start, plan.out.string());
  const Replayed replayed = Replay(options.log_path, plan.survey, &feed);
  const int interrupted_by = replayed.interrupted_by;
  feed.Finish(plan.out.string());
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  // The data's time since the SLAM started, as a run's sim time.
  const double span_s = replayed.fed.last_t_s - plan.header.t_start_s;
  const nlohmann::json timing = {{"wall_time_s", wall_s},
                                 {"realtime_factor", wall_s > 0 ? span_s / wall_s : 0.0}};
  io::WriteFileAtomically((plan.out / "timing.json").string(), timing.dump(2) + "\n");

  PrintSurvey(options.log_path, replayed.fed, span_s, wall_s);
  const bool complete = !plan.survey.cut && interrupted_by == 0;
  const metrics::RunMetrics scored = ScoreReplay(plan, feed, world.get(), complete, span_s, wall_s);
  std::printf(
      "  wrote %s/{scenario.yaml,estimate.tum,slam.json,map.pcd%s,timing.json,metrics.json%s}\n",
      plan.out.string().c_str(), plan.scenario.output.octomap_resolution_m > 0.0 ? ",map.bt" : "",
      plan.truth.empty() ? "" : ",ground_truth.tum");
  WriteReport(plan, world.get());
  if (interrupted_by != 0) {
    std::fprintf(stderr, "nodlab replay: interrupted by %s; kept what was replayed in %s\n",
                 SignalName(interrupted_by), plan.out.string().c_str());
    return 128 + interrupted_by;  // as a shell reports a process the signal ended
  }
  if (plan.survey.cut) {
    std::fprintf(stderr, "nodlab replay: %s; kept what was replayed in %s\n",
                 plan.survey.cut->c_str(), plan.out.string().c_str());
    return kExitRunFailed;
  }
  return CheckGate("nodlab replay", plan.scenario.gate, scored);
}

}  // namespace nodlab::cli
