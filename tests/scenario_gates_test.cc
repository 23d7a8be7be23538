// The scenario gates CI runs: short missions whose scenario files carry regression budgets
// (`gate:`). Each is flown by `nodlab run` as a user would; its metrics.json must meet the
// budgets the scenario states, and `nodlab run` must say so with its exit code. A gate that
// cannot fail would be worthless, so the last case regresses the SLAM on purpose (the IMU
// compensator off) and expects the run to fail its gate.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "scenarios/scenario.h"
#include "tests/test_support.h"

using namespace nodlab;

namespace {

void CheckGate(const std::string& relative) {
  const std::string path = test::SourcePath(relative);
  const scenario::Scenario scenario = scenario::LoadScenario(path, {});
  REQUIRE(scenario.gate.max_drift_pct > 0.0);
  test::TempDir dir;
  const test::CliResult run = test::RunNodlab({"run", path, "--out", dir.path()});
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);
  const nlohmann::json m = nlohmann::json::parse(test::ReadFile(dir.File("metrics.json")));
  INFO(relative << ": drift " << m["loop_closure_drift_pct"] << "%, ATE " << m["ate_rmse_m"]
                << " m, map error p95 " << m["map_error_p95_m"] << " m");
  CHECK(m["pass"].get<bool>());
  CHECK(m["loop_closure_drift_pct"].get<double>() <= scenario.gate.max_drift_pct);
  CHECK(m["loop_closure_drift_pct"].get<double>() <= m["drift_target_pct"].get<double>());
  if (scenario.gate.max_ate_m > 0.0)
    CHECK(m["ate_rmse_m"].get<double>() <= scenario.gate.max_ate_m);
  if (scenario.gate.max_map_error_p95_m > 0.0) {
    CHECK(m["map_error_p95_m"].get<double>() <= scenario.gate.max_map_error_p95_m);
  }
  CHECK(run.out.find("gate: PASS") != std::string::npos);
}

// A gate flown with the SLAM regressed by `set`: it must fail its gate (exit code 4), with
// metrics.json written; its figures are returned.
nlohmann::json FlyRegressed(const std::string& relative, const std::string& set,
                            const test::TempDir& dir, test::CliResult* run) {
  *run = test::RunNodlab({"run", test::SourcePath(relative), "--out", dir.path(), "--set", set});
  INFO(run->out << run->err);
  CHECK(run->exit_code == 4);
  return nlohmann::json::parse(test::ReadFile(dir.File("metrics.json")));
}

}  // namespace

TEST_CASE("gate: a shortened indoor loop at 2 m/s and 1 rad/s meets its budgets", "[gate]") {
  CheckGate("scenarios/gates/indoor_short.yaml");
}

TEST_CASE("gate: the room-turn mission meets its budgets", "[gate]") {
  CheckGate("scenarios/gates/room_turn.yaml");
}

TEST_CASE("gate: a short outdoor leg meets its budgets", "[gate]") {
  CheckGate("scenarios/gates/outdoor_short.yaml");
}

TEST_CASE("gate: a short leg of a held-out floor (the atrium) meets its budgets", "[gate]") {
  CheckGate("scenarios/gates/heldout_atrium.yaml");
}

TEST_CASE("gate: once round a held-out floor's ring corridor (the school) meets its budgets",
          "[gate]") {
  CheckGate("scenarios/gates/heldout_school.yaml");
}

TEST_CASE("gate: once round a held-out floor's round gallery (the museum) meets its budgets",
          "[gate]") {
  CheckGate("scenarios/gates/heldout_museum.yaml");
}

TEST_CASE("gate: up a held-out floor's stair hall to its upper storey meets its budgets",
          "[gate]") {
  CheckGate("scenarios/gates/heldout_stairwell.yaml");
}

TEST_CASE(
    "gate: a held-out floor's long corridor, blind along its axis for seconds, meets its "
    "budgets",
    "[gate]") {
  CheckGate("scenarios/gates/heldout_corridor.yaml");
}

TEST_CASE(
    "the corridor gate fails when the IMU's whole velocity change is carried where the map "
    "does not see",
    "[gate]") {
  test::TempDir dir;
  test::CliResult run;
  const nlohmann::json m = FlyRegressed("scenarios/gates/heldout_corridor.yaml",
                                        "slam.unseen_velocity_sigma_mps=0", dir, &run);
  // Weighed, this seed drifts 0.02 % (ATE 0.25 m); carried whole, 12.35 % (5.69 m).
  CHECK(m["loop_closure_drift_pct"].get<double>() > 1.0);
  CHECK(run.err.find("nodlab run: gate: loop-closure drift") != std::string::npos);
}

TEST_CASE("gate: the shortened indoor loop with a gyro 5 % off in scale meets its budgets",
          "[gate]") {
  CheckGate("scenarios/gates/gyro_scale.yaml");
}

TEST_CASE("the gyro-scale gate fails when the scale is not learnt", "[gate]") {
  test::TempDir dir;
  test::CliResult run;
  const nlohmann::json m =
      FlyRegressed("scenarios/gates/gyro_scale.yaml", "slam.heading_scale=false", dir, &run);
  // Learnt, this seed's ATE is 0.080 m; unlearnt 0.19 m, against a budget of 0.12.
  const scenario::Scenario gate =
      scenario::LoadScenario(test::SourcePath("scenarios/gates/gyro_scale.yaml"), {});
  CHECK(m["ate_rmse_m"].get<double>() > 1.3 * gate.gate.max_ate_m);
  CHECK(run.err.find("nodlab run: gate: ATE RMSE") != std::string::npos);
  const nlohmann::json slam = nlohmann::json::parse(test::ReadFile(dir.File("slam.json")));
  CHECK(slam["heading_scale_error"].get<double>() == 0.0);
}

TEST_CASE("gate: a regressed SLAM fails the room-turn gate with exit code 4", "[gate]") {
  test::TempDir dir;
  test::CliResult run;
  const nlohmann::json m =
      FlyRegressed("scenarios/gates/room_turn.yaml", "slam.imu=false", dir, &run);
  CHECK(m["loop_closure_drift_pct"].get<double>() > 1.0);  // beyond the paper's 1 %
  CHECK(run.err.find("nodlab run: gate: loop-closure drift") != std::string::npos);
  // Everything was still written: the failure is in the scores, not the run.
  CHECK(!test::ReadFile(dir.File("report.html")).empty());
}
