#include "cli/prepared_run.h"

namespace nodlab::cli {

PreparedRun PrepareRun(const std::string& scenario_path,
                       const std::vector<std::string>& overrides) {
  PreparedRun run;
  try {
    run.scenario = scenario::LoadScenario(
        scenario_path.empty() ? scenario::DefaultScenarioPath() : scenario_path, overrides);
  } catch (const scenario::ConfigError& e) {
    throw InputError(e.what());
  }
  const scenario::Scenario& s = run.scenario;
  try {
    run.world = std::make_unique<sim::WorldModel>(scenario::LoadWorld(s));
  } catch (const sim::SimError& e) {
    throw InputError(scenario::OriginOf(s, "world") + ": world: " + e.what());
  }
  try {
    run.simulation = std::make_unique<sim::Simulation>(*run.world, s.flight);
  } catch (const sim::RouteError& e) {
    const int index = e.waypoint_index();
    const std::string key = index == sim::RouteError::kTakeoffHeight ? "mission.takeoff_height_m"
                            : index == sim::RouteError::kTakeoffSpot
                                ? "mission.takeoff_xy_m"
                                : "mission.waypoints_m[" + std::to_string(index) + "]";
    throw InputError(scenario::OriginOf(s, key) + ": " + key + ": " + e.what());
  } catch (const sim::SimError& e) {
    throw InputError(scenario::OriginOf(s, "vehicle") + ": vehicle: " + e.what());
  }
  return run;
}

}  // namespace nodlab::cli
