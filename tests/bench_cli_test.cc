// `nodlab bench slam` as a user runs it: repeated passes over one recorded stream, the fastest
// reported beside the median, and the passes' poses compared; a bad option is bad input.
#include <catch2/catch.hpp>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;

TEST_CASE("bench slam reports the fastest of its passes, their median, and that they agree",
          "[cli]") {
  const test::CliResult r =
      test::RunNodlab({"bench", "slam", "--scenario", test::SourcePath("scenarios/room_turn.yaml"),
                       "--repeat", "3", "--json"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["repeats"] == 3);
  // The core reads no clock and no thread timing enters lockstep: every pass is the same.
  CHECK(j["passes_identical"] == true);
  const double fastest = j["cpu_ms_per_sensor_s"];
  CHECK(fastest > 0.0);
  CHECK(fastest <= j["cpu_ms_per_sensor_s_median"].get<double>());
  CHECK(j["realtime_factor"].get<double>() == Approx(1e3 / fastest).epsilon(1e-9));
  // The stages divide the fastest pass: odometry and mapping timed, the features the rest.
  const double odometry = j["odometry_ms_per_sensor_s"], mapping = j["mapping_ms_per_sensor_s"];
  CHECK(odometry > 0.0);
  CHECK(mapping > 0.0);
  CHECK(j["features_ms_per_sensor_s"].get<double>() > 0.0);
  CHECK(j["features_ms_per_sensor_s"].get<double>() + odometry + mapping ==
        Approx(fastest).epsilon(1e-9));
  CHECK(j["sweeps"].get<int>() > 10);
}

TEST_CASE("a bad command-line option is bad input: one line, exit code 2", "[cli]") {
  const test::CliResult zero = test::RunNodlab({"bench", "slam", "--repeat", "0"});
  CHECK(zero.exit_code == 2);
  CHECK_THAT(zero.err, Contains("--repeat"));
  CHECK(std::count(zero.err.begin(), zero.err.end(), '\n') == 1);
  const test::CliResult unknown = test::RunNodlab({"run", "--no-such-option"});
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Contains("--no-such-option"));
  CHECK(test::RunNodlab({"--help"}).exit_code == 0);
}
