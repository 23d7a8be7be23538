// `nodlab metrics` as a user runs it on TUM files: the table, the JSON (the same figures as the
// library), the drift gate's exit code, and bad input refused with one line and exit code 2.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "metrics/tum_trajectory.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

// Ground truth: 100 m along x at 1 m/s, 200 Hz. Estimate: 4 Hz, drifting sideways by
// drift_m over the line.
void WriteLine(const test::TempDir& dir, double drift_m) {
  metrics::TumWriter gt(dir.File("gt.tum"));
  for (int k = 0; k <= 20000; ++k) {
    gt.Write(k / 200.0, Eigen::Vector3d(k / 200.0, 0, 1.5), Eigen::Quaterniond::Identity());
  }
  gt.Close();
  metrics::TumWriter est(dir.File("est.tum"));
  for (int k = 0; k <= 400; ++k) {
    est.Write(k / 4.0, Eigen::Vector3d(k / 4.0, drift_m * k / 400.0, 1.5),
              Eigen::Quaterniond::Identity());
  }
  est.Close();
}

}  // namespace

TEST_CASE("nodlab metrics prints the drift against its target, PASS or FAIL, exit 0") {
  test::TempDir dir;
  WriteLine(dir, 1.5);
  const test::CliResult indoor =
      test::RunNodlab({"metrics", dir.File("gt.tum"), dir.File("est.tum")});
  CHECK(indoor.exit_code == 0);
  CHECK(indoor.err.empty());
  CHECK_THAT(indoor.out,
             Contains("loop-closure drift                  1.500 %   target 1.0 %   FAIL"));
  CHECK_THAT(indoor.out, Contains("401 poses matched"));
  const test::CliResult outdoor = test::RunNodlab(
      {"metrics", dir.File("gt.tum"), dir.File("est.tum"), "--environment", "outdoor"});
  CHECK_THAT(outdoor.out, Contains("1.500 %   target 2.5 %   PASS"));
}

TEST_CASE("nodlab metrics --json gives the figures, --gate fails a missed target with code 4") {
  test::TempDir dir;
  WriteLine(dir, 0.5);
  const test::CliResult r =
      test::RunNodlab({"metrics", dir.File("gt.tum"), dir.File("est.tum"), "--json"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["environment"] == "indoor");
  CHECK(j["path_length_m"].get<double>() == Approx(100.0).epsilon(1e-9));
  CHECK(j["end_error_m"].get<double>() == Approx(0.5).epsilon(1e-6));
  CHECK(j["loop_closure_drift_pct"].get<double>() == Approx(0.5).epsilon(1e-6));
  CHECK(j["pass"] == true);
  CHECK(j["rpe_trans_pct"].get<double>() == Approx(0.5).epsilon(1e-5));
  CHECK(j["segments"].size() == 5);
  CHECK(j["segments"][0]["length_m"] == 10.0);
  CHECK(j["error_vs_distance"]["distance_m"].size() == 401);
  CHECK(j["max_speed_mps"].get<double>() == Approx(1.0).epsilon(1e-6));

  CHECK(test::RunNodlab({"metrics", dir.File("gt.tum"), dir.File("est.tum"), "--gate"}).exit_code ==
        0);
  WriteLine(dir, 1.5);
  const test::CliResult failed =
      test::RunNodlab({"metrics", dir.File("gt.tum"), dir.File("est.tum"), "--gate"});
  CHECK(failed.exit_code == 4);
  CHECK_THAT(failed.out, Contains("FAIL"));
  CHECK(test::RunNodlab({"metrics", dir.File("gt.tum"), dir.File("est.tum"), "--gate",
                         "--environment", "outdoor"})
            .exit_code == 0);
}

TEST_CASE("nodlab metrics refuses bad input with one line naming the file, exit code 2") {
  test::TempDir dir;
  WriteLine(dir, 0.5);
  const std::string gt = dir.File("gt.tum");
  dir.Write("short.tum", "# t x y z qx qy qz qw\n0 0 0 0 0 0 0 1\n1 1 0 0 0 0 1\n");
  dir.Write("late.tum", "500 0 0 0 0 0 0 1\n501 1 0 0 0 0 0 1\n");
  dir.Write("one.tum", "100 0 0 0 0 0 0 1\n101 1 0 0 0 0 0 1\n");
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{gt, dir.File("short.tum")},
       dir.File("short.tum") + ":3: expected 8 numbers (t x y z qx qy qz qw), found 7"},
      {{gt, dir.File("gone.tum")}, dir.File("gone.tum") + ": cannot open"},
      {{dir.File("gone.tum"), dir.File("est.tum")}, dir.File("gone.tum") + ": cannot open"},
      {{gt, dir.File("late.tum")},
       dir.File("late.tum") + " against " + gt + ": the time spans do not overlap"},
      {{gt, dir.File("one.tum")},
       dir.File("one.tum") + " against " + gt + ": 1 estimate pose(s) within"},
      {{gt, dir.File("est.tum"), "--environment", "moon"},
       "--environment: expected indoor or outdoor, got 'moon'"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"metrics"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const test::CliResult r = test::RunNodlab(args);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, StartsWith("nodlab: " + c.expected));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());
  }
}
