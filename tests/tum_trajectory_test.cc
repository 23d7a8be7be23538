// TUM files read back: what the writer writes, comments and blank lines, quaternions normalised,
// and each kind of malformed line refused with its file and line.
#include <catch2/catch.hpp>

#include "metrics/trajectory_error.h"
#include "metrics/tum_trajectory.h"
#include "tests/test_support.h"

using namespace nodlab;

TEST_CASE("ReadTum reads what TumWriter writes") {
  test::TempDir dir;
  const std::string path = dir.File("t.tum");
  metrics::TumWriter writer(path);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  writer.Write(0.0, Eigen::Vector3d(1, 2, 3), Eigen::Quaterniond::Identity());
  writer.Write(0.005, Eigen::Vector3d(-1.5, 0.25, 7), q);
  writer.Close();
  const metrics::Trajectory t = metrics::ReadTum(path);
  CHECK(t.source == path);
  REQUIRE(t.poses.size() == 2);
  CHECK(t.poses[1].t_s == 0.005);
  CHECK((t.poses[1].p_world_m - Eigen::Vector3d(-1.5, 0.25, 7)).norm() < 1e-12);
  CHECK(t.poses[1].q_world_body.angularDistance(q) < 1e-8);
}

TEST_CASE("ReadTum skips comments and blank lines and normalises quaternions") {
  test::TempDir dir;
  const std::string path = dir.Write("t.tum",
                                     "# timestamp tx ty tz qx qy qz qw\n"
                                     "\n"
                                     "0 0 0 0 0 0 0 2\n"
                                     "   # indented comment\r\n"
                                     "1.5\t1 2 3 0 0 3 4\r\n");
  const metrics::Trajectory t = metrics::ReadTum(path);
  REQUIRE(t.poses.size() == 2);
  CHECK(t.poses[0].q_world_body.w() == 1.0);
  CHECK(t.poses[1].t_s == 1.5);
  CHECK(t.poses[1].q_world_body.z() == Approx(0.6));
  CHECK(t.poses[1].q_world_body.w() == Approx(0.8));
}

TEST_CASE("ReadTum refuses a malformed line with FILE:LINE: what is wrong") {
  test::TempDir dir;
  const std::string good = "# header\n0 0 0 0 0 0 0 1\n";
  struct Case {
    std::string line;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"1 0 0 0 0 0 1", "expected 8 numbers (t x y z qx qy qz qw), found 7"},
      {"1 0 0 0 0 0 0 1 9", "expected 8 numbers (t x y z qx qy qz qw), found 9"},
      {"1 0 abc 0 0 0 0 1", "y: 'abc' is not a number"},
      {"1 0 0 0 0 0 0 1x", "qw: '1x' is not a number"},
      {"1 nan 0 0 0 0 0 1", "x: 'nan' is not finite"},
      {"1 0 0 inf 0 0 0 1", "z: 'inf' is not finite"},
      {"0 1 0 0 0 0 0 1", "time 0 s is not after the previous pose's 0 s"},
      {"1 0 0 0 0 0 0 0", "the quaternion is zero"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.Write("bad.tum", good + c.line + "\n0 0 0 0 0 0 0 1\n");
    CHECK_THROWS_MATCHES(metrics::ReadTum(path), metrics::TrajectoryError,
                         Catch::Matchers::Message(path + ":3: " + c.expected));
  }
}

TEST_CASE("ReadTum names a missing or empty file") {
  test::TempDir dir;
  CHECK_THROWS_MATCHES(
      metrics::ReadTum(dir.File("gone.tum")), metrics::TrajectoryError,
      Catch::Matchers::Message(dir.File("gone.tum") + ": cannot open (No such file or directory)"));
  const std::string empty = dir.Write("empty.tum", "# nothing\n");
  CHECK_THROWS_MATCHES(metrics::ReadTum(empty), metrics::TrajectoryError,
                       Catch::Matchers::Message(empty + ": no poses"));
}
