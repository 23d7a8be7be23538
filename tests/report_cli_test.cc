// `nodlab report` end to end on a small fixture run (the shipped closed room, synthetic
// trajectories, map and metrics.json): the page is self-contained, the same bytes for the same
// files, and headless Chromium renders it with content and without a console error; missing
// inputs degrade to "not available" or, for the required files, to one line and exit code 2.
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/point_cloud_file.h"
#include "scenarios/scenario.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;

namespace fs = std::filesystem;

namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The room_turn square flown in closed_room.xml, at 5 cm steps; the estimate drifts by 1 % of the
// distance along x and 0.5 % along y.
struct FixturePaths {
  std::string truth, estimate;
  std::vector<double> distance_m, error_m;
};

FixturePaths SquareFlight() {
  const std::vector<Eigen::Vector3d> corners = {
      {0, 0, 0.13},     {0, 0, 1.2},       {1.5, -1.5, 1.2}, {1.5, 1.5, 1.5},
      {-1.5, 1.5, 1.5}, {-1.5, -1.5, 1.2}, {0, 0, 1.2},      {0, 0, 0.13}};
  FixturePaths f;
  std::ostringstream truth, estimate;
  double t_s = 0.0, s_m = 0.0;
  for (size_t leg = 0; leg + 1 < corners.size(); ++leg) {
    const Eigen::Vector3d a = corners[leg], b = corners[leg + 1];
    const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.05));
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / steps);
      const Eigen::Vector3d drift(0.01 * s_m, 0.005 * s_m, 0.0);
      truth << t_s << " " << p.x() << " " << p.y() << " " << p.z() << " 0 0 0 1\n";
      const Eigen::Vector3d e = p + drift;
      estimate << t_s << " " << e.x() << " " << e.y() << " " << e.z() << " 0 0 0 1\n";
      f.distance_m.push_back(s_m);
      f.error_m.push_back(drift.norm());
      t_s += 0.05;
      s_m += (b - a).norm() / steps;
    }
  }
  f.truth = truth.str();
  f.estimate = estimate.str();
  return f;
}

// The room's walls (|x| = 3.5, |y| = 3), floor and ceiling (z = 0, 3) at 0.1 m.
std::vector<Eigen::Vector3d> RoomMap() {
  std::vector<Eigen::Vector3d> points;
  for (double a = -3.5; a <= 3.5; a += 0.1) {
    for (double z = 0.0; z <= 3.0; z += 0.1) {
      points.emplace_back(a, -3.0, z);
      points.emplace_back(a, 3.0, z);
      if (std::abs(a) <= 3.0) {
        points.emplace_back(-3.5, a, z);
        points.emplace_back(3.5, a, z);
      }
    }
    for (double b = -3.0; b <= 3.0; b += 0.1) {
      points.emplace_back(a, b, 0.0);
      points.emplace_back(a, b, 3.0);
    }
  }
  return points;
}

// Every key of metrics.json, as `nodlab run` writes them (the README's table).
nlohmann::json FixtureMetrics(const FixturePaths& f) {
  return {{"environment", "indoor"},
          {"matched_poses", f.distance_m.size()},
          {"t_start_s", 0.0},
          {"t_end_s", 0.05 * (f.distance_m.size() - 1)},
          {"path_length_m", f.distance_m.back()},
          {"end_error_m", f.error_m.back()},
          {"loop_closure_drift_pct", 0.62},
          {"drift_target_pct", 1.0},
          {"pass", true},
          {"ate_rmse_m", 0.071},
          {"ate_rmse_aligned_m", nullptr},
          {"rpe_trans_pct", 1.1},
          {"rpe_rot_deg_per_m", 0.02},
          {"yaw_drift_deg", 0.4},
          {"max_speed_mps", 1.14},
          {"max_turn_rate_radps", 1.1},
          {"map_error_mean_m", 0.021},
          {"map_error_p95_m", 0.058},
          {"octomap_precision", 0.93},
          {"octomap_recall", 0.81},
          {"sim_time_s", 45.7},
          {"wall_time_s", 9.1},
          {"realtime_factor", 5.0},
          {"slam_cpu_s", 3.2},
          {"peak_rss_mb", 140},
          {"segments",
           {{{"length_m", 2.0}, {"trans_pct", 1.2}, {"rot_deg_per_m", 0.03}, {"count", 12}},
            {{"length_m", 5.0}, {"trans_pct", 1.1}, {"rot_deg_per_m", 0.02}, {"count", 8}},
            {{"length_m", 10.0}, {"trans_pct", nullptr}, {"rot_deg_per_m", 0.01}, {"count", 2}}}},
          {"error_vs_distance", {{"distance_m", f.distance_m}, {"error_m", f.error_m}}}};
}

// A run folder as `nodlab run` leaves it; with_slam adds estimate.tum, map.pcd and metrics.json.
void WriteFixtureRun(const test::TempDir& dir, bool with_slam) {
  const scenario::Scenario s =
      scenario::LoadScenario(test::SourcePath("scenarios/room_turn.yaml"), {});
  dir.Write("scenario.yaml", scenario::ScenarioToYaml(s));
  const FixturePaths f = SquareFlight();
  dir.Write("ground_truth.tum", f.truth);
  dir.Write("flight.json", "{\"status\": \"landed\", \"sim_time_s\": 45.7}\n");
  if (!with_slam) return;
  dir.Write("estimate.tum", f.estimate);
  io::WritePcd(dir.File("map.pcd"), RoomMap());
  dir.Write("slam.json",
            "{\"sweeps\": 47, \"odometry_degenerate\": 1, \"mapping_degenerate\": 0, "
            "\"heading_scale_error\": -0.01184, \"heading_scale_sigma\": 0.00171, "
            "\"accel_bias_mps2\": [0.0461, -0.0544, 0.0012]}\n");
  dir.Write("metrics.json", FixtureMetrics(f).dump(2));
}

struct Screenshot {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  std::string console;  // the page's console messages from Chromium's log, one per line
};

// Chromium logs each console message (an error, an uncaught exception) as "...:CONSOLE(...)".
std::string ConsoleLines(const std::string& log) {
  std::istringstream lines(log);
  std::string line, console;
  while (std::getline(lines, line)) {
    if (line.find(":CONSOLE") != std::string::npos) console += line + "\n";
  }
  return console;
}

// Headless Chromium's picture of the page, its own profile so that parallel tests do not share.
Screenshot ShootInChromium(const std::string& html_path, const test::TempDir& scratch) {
  const std::string png = scratch.File("screenshot.png"), log = scratch.File("chromium.log");
  const std::string command =
      "/usr/bin/chromium --headless --no-sandbox --disable-gpu --no-first-run "
      "--user-data-dir='" +
      scratch.File("profile") +
      "' --enable-logging=stderr --v=0 "
      "--window-size=1200,5000 --screenshot='" +
      png + "' 'file://" + html_path + "' >/dev/null 2>'" + log + "'";
  REQUIRE(fs::exists("/usr/bin/chromium"));  // scripts/setup.sh installs it
  const int status = std::system(command.c_str());
  Screenshot shot;
  shot.console = ConsoleLines(test::ReadFile(log));
  INFO(test::ReadFile(log));
  REQUIRE(status == 0);
  int channels = 0;
  unsigned char* pixels = stbi_load(png.c_str(), &shot.width, &shot.height, &channels, 3);
  REQUIRE(pixels != nullptr);
  shot.rgb.assign(pixels, pixels + static_cast<size_t>(shot.width) * shot.height * 3);
  stbi_image_free(pixels);
  return shot;
}

// Pixels within 4 of the colour in every channel.
int PixelsNear(const Screenshot& shot, int r, int g, int b) {
  int n = 0;
  for (size_t i = 0; i + 2 < shot.rgb.size(); i += 3) {
    n += std::abs(shot.rgb[i] - r) <= 4 && std::abs(shot.rgb[i + 1] - g) <= 4 &&
         std::abs(shot.rgb[i + 2] - b) <= 4;
  }
  return n;
}

}  // namespace

TEST_CASE("nodlab report writes a self-contained page that Chromium renders without an error") {
  test::TempDir run;
  WriteFixtureRun(run, true);
  const test::CliResult result = test::RunNodlab({"report", run.path()});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Contains(run.File("report.html")));
  CHECK(result.err.empty());
  const std::string html = test::ReadFile(run.File("report.html"));

  // Five plots, one picture; nothing fetched, nothing run.
  CHECK(Count(html, "<svg") == 5);
  CHECK(Count(html, "<img ") == 1);
  CHECK(Count(html, "src=\"data:image/png;base64,iVBORw0KGgo") == 1);
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("href=\"http") == std::string::npos);
  CHECK_THAT(html, Contains("<div class=\"verdict pass\">PASS</div>"));
  CHECK_THAT(html, Contains("<td class=\"value\">0.62 %</td>"));
  CHECK_THAT(html, Contains("<td class=\"value\">0.930</td>"));             // OctoMap precision
  CHECK_THAT(html, Contains("<td class=\"value na\">not available</td>"));  // aligned ATE: null
  // What the SLAM learnt of its IMU, from slam.json.
  CHECK_THAT(html, Contains("<td class=\"value\">-1.18 ± 0.17 %</td>"));
  CHECK_THAT(html, Contains("<td class=\"value\">0.046, -0.054, 0.001 m/s²</td>"));
  for (const char* label :
       {"x [m]", "y [m]", "z [m]", "distance travelled [m]", "position error [m]",
        "segment length [m]", "translational error [%]", "rotational error [deg/m]"}) {
    CHECK_THAT(html, Contains(label));
  }
  // No temporary file left beside it.
  for (const auto& entry : fs::directory_iterator(run.path())) {
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
  }

  test::TempDir scratch;
  const Screenshot shot = ShootInChromium(run.File("report.html"), scratch);
  CHECK(shot.console == "");
  CHECK(shot.width == 1200);
  std::set<uint32_t> colours;
  size_t non_white = 0;
  for (size_t i = 0; i + 2 < shot.rgb.size(); i += 3) {
    colours.insert(shot.rgb[i] << 16 | shot.rgb[i + 1] << 8 | shot.rgb[i + 2]);
    non_white += shot.rgb[i] < 245 || shot.rgb[i + 1] < 245 || shot.rgb[i + 2] < 245;
  }
  CHECK(colours.size() > 1000);  // plots, palette and the render, not a blank page
  CHECK(non_white > shot.rgb.size() / 3 / 20);
  CHECK(PixelsNear(shot, 0x2e, 0x7d, 0x32) > 5000);  // the PASS banner
  CHECK(PixelsNear(shot, 0x44, 0x01, 0x54) > 2000);  // the floor's colour in the top view
}

TEST_CASE("the report is the same bytes for the same files, and --out puts it elsewhere") {
  test::TempDir run;
  WriteFixtureRun(run, true);
  REQUIRE(test::RunNodlab({"report", run.path(), "--out", run.File("a.html")}).exit_code == 0);
  REQUIRE(test::RunNodlab({"report", run.path(), "--out", run.File("b.html")}).exit_code == 0);
  CHECK(!fs::exists(run.File("report.html")));
  const std::string a = test::ReadFile(run.File("a.html"));
  CHECK(a.size() > 10000);
  CHECK(a == test::ReadFile(run.File("b.html")));
}

TEST_CASE("a heading scale the SLAM did not learn reads so, not as a learnt 0 %") {
  test::TempDir run;
  WriteFixtureRun(run, true);
  // What slam.json holds where the heading is not held to the autopilot's (orientation off).
  run.Write("slam.json",
            "{\"sweeps\": 47, \"heading_scale_error\": 0.0, \"heading_scale_sigma\": 0.0}\n");
  REQUIRE(test::RunNodlab({"report", run.path()}).exit_code == 0);
  const std::string html = test::ReadFile(run.File("report.html"));
  CHECK_THAT(html, Contains("<td>gyro heading scale error, learnt</td><td class=\"value\">not "
                            "learnt</td>"));
  CHECK(html.find("± 0.00 %") == std::string::npos);
  CHECK_THAT(html, Contains("<td>accelerometer bias, learnt (body x, y, z)</td><td class=\"value "
                            "na\">not available</td>"));  // none in the file
}

TEST_CASE("without SLAM outputs or metrics.json the report still renders, saying what is missing") {
  test::TempDir run;
  WriteFixtureRun(run, false);
  const test::CliResult result = test::RunNodlab({"report", run.path()});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const std::string html = test::ReadFile(run.File("report.html"));
  CHECK(Count(html, "<svg") == 1);  // the true trajectory alone
  CHECK(Count(html, "<img ") == 1);
  CHECK_THAT(html, Contains("<div class=\"verdict na\">NOT AVAILABLE</div>"));
  CHECK_THAT(html, Contains("the run folder has no metrics.json"));
  CHECK_THAT(html, Contains("not available: the run folder has no map.pcd"));
  CHECK(Count(html, "<td class=\"value na\">not available</td>") >= 12);
}

TEST_CASE("an empty estimate.tum (a run stopped before its first estimate) draws the truth alone") {
  test::TempDir run;
  WriteFixtureRun(run, true);
  const test::CliResult full = test::RunNodlab({"report", run.path(), "--out", run.File("a.html")});
  REQUIRE(full.exit_code == 0);
  CHECK_THAT(test::ReadFile(run.File("a.html")), Contains("LOAM estimate"));
  run.Write("estimate.tum", "");
  const test::CliResult result = test::RunNodlab({"report", run.path()});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const std::string html = test::ReadFile(run.File("report.html"));
  CHECK(html.find("LOAM estimate") == std::string::npos);
  CHECK_THAT(html, Contains("<div class=\"verdict pass\">PASS</div>"));  // metrics.json still read
}

TEST_CASE("a missing folder or required file, or a malformed one, is one line and exit code 2") {
  test::TempDir run;
  const test::CliResult no_dir = test::RunNodlab({"report", run.File("nowhere")});
  CHECK(no_dir.exit_code == 2);
  CHECK(no_dir.err == "nodlab: " + run.File("nowhere") + ": no such run folder\n");

  WriteFixtureRun(run, true);
  fs::remove(run.File("ground_truth.tum"));
  const test::CliResult no_truth = test::RunNodlab({"report", run.path()});
  CHECK(no_truth.exit_code == 2);
  CHECK(no_truth.err ==
        "nodlab: " + run.File("ground_truth.tum") + ": missing (not a finished run?)\n");

  WriteFixtureRun(run, true);
  fs::remove(run.File("scenario.yaml"));
  const test::CliResult no_scenario = test::RunNodlab({"report", run.path()});
  CHECK(no_scenario.exit_code == 2);
  CHECK_THAT(no_scenario.err, Contains(run.File("scenario.yaml") + ": missing"));

  WriteFixtureRun(run, true);
  run.Write("metrics.json", "{\"path_length_m\": 12.0,");
  const test::CliResult bad_json = test::RunNodlab({"report", run.path()});
  CHECK(bad_json.exit_code == 2);
  CHECK_THAT(bad_json.err, Contains(run.File("metrics.json") + ": "));
  CHECK(Count(bad_json.err, "\n") == 1);

  nlohmann::json no_recall = FixtureMetrics(SquareFlight());
  no_recall.erase("octomap_recall");
  run.Write("metrics.json", no_recall.dump(2));
  const test::CliResult missing_key = test::RunNodlab({"report", run.path()});
  CHECK(missing_key.exit_code == 2);
  CHECK(missing_key.err == "nodlab: " + run.File("metrics.json") + ": octomap_recall: missing\n");

  run.Write("metrics.json", "{}");
  run.Write("estimate.tum", "0 1 2 3 0 0 0 1\n0.25 1 2\n");
  const test::CliResult bad_tum = test::RunNodlab({"report", run.path()});
  CHECK(bad_tum.exit_code == 2);
  CHECK(bad_tum.err == "nodlab: " + run.File("estimate.tum") +
                           ":2: expected 8 numbers (t x y z qx qy qz qw), found 3\n");
  CHECK(!fs::exists(run.File("report.html")));

  run.Write("estimate.tum", "");
  const std::string nowhere = run.File("no/such/folder/report.html");
  const test::CliResult bad_out = test::RunNodlab({"report", run.path(), "--out", nowhere});
  CHECK(bad_out.exit_code == 2);
  CHECK(bad_out.err ==
        "nodlab: --out " + nowhere + ": no folder " + run.File("no/such/folder") + "\n");
}

TEST_CASE("without gnuplot on PATH the report fails saying so, and writes nothing") {
  test::TempDir run;
  WriteFixtureRun(run, true);
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", run.File("empty").c_str(), 1);
  const test::CliResult result = test::RunNodlab({"report", run.path()});
  setenv("PATH", saved.c_str(), 1);
  CHECK(result.exit_code == 1);
  CHECK_THAT(result.err, Contains("gnuplot: not found on PATH"));
  CHECK_THAT(result.err, EndsWith("(apt-get install gnuplot-nox, or scripts/setup.sh)\n"));
  CHECK(!fs::exists(run.File("report.html")));
}
