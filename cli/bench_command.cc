#include "cli/bench_command.h"

#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/cpu_time.h"
#include "cli/prepared_run.h"

namespace nodlab::cli {
int BenchSim(const std::string& scenario_path, bool json) {
  PreparedRun run = PrepareRun(scenario_path, {});
  const std::string& path = run.scenario.file;
  sim::Simulation& sim = *run.simulation;
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  while (sim.running()) sim.Step();
  const double cpu_s = ThreadCpuSeconds() - cpu_start;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double steps = static_cast<double>(sim.step_count());

  nlohmann::json j = {{"scenario", path},
                      {"status", sim::FlightStatusName(sim.status())},
                      {"sim_time_s", sim.time_s()},
                      {"steps", sim.step_count()},
                      {"cpu_s", cpu_s},
                      {"wall_s", wall_s},
                      {"realtime_factor", sim.time_s() / cpu_s},
                      {"realtime_factor_wall", sim.time_s() / wall_s},
                      {"steps_per_cpu_s", steps / cpu_s},
                      {"us_per_step", 1e6 * cpu_s / steps}};
  if (json) {
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("nodlab bench sim: physics + controller, one thread, %s\n", path.c_str());
    std::printf("  %-26s %12s\n", "mission status", sim::FlightStatusName(sim.status()));
    std::printf("  %-26s %12.1f\n", "sim time [s]", sim.time_s());
    std::printf("  %-26s %12lld\n", "steps", static_cast<long long>(sim.step_count()));
    std::printf("  %-26s %12.3f\n", "thread CPU time [s]", cpu_s);
    std::printf("  %-26s %12.2f\n", "CPU per step [us]", 1e6 * cpu_s / steps);
    std::printf("  %-26s %12.0f\n", "real-time factor (CPU)", sim.time_s() / cpu_s);
    std::printf("  %-26s %12.0f\n", "real-time factor (wall)", sim.time_s() / wall_s);
  }
  return kExitOk;
}

}  // namespace nodlab::cli
