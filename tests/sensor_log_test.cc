// The sensor log (io/sensor_log_format.h) on its own: every field comes back bit for bit, and
// each kind of damage is reported at the byte where the damaged record starts, computed here
// from the format's layout rather than taken from the reader. A recording cut short is told from
// a corrupt one.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

#include "io/sensor_log_reader.h"
#include "io/sensor_log_writer.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;

namespace {

io::SensorLogHeader TestHeader() {
  io::SensorLogHeader h;
  h.scenario_yaml = "seed: 7\nmission:\n  speed_mps: 1.5\n";
  h.mount.T_body_hinge.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  h.mount.T_body_hinge.translation() = Eigen::Vector3d(0.1, -0.02, 0.0712345678901234);
  h.mount.axis_hinge = Eigen::Vector3d(0.01, 1.0, 0.0).normalized();
  h.mount.T_hinge_lidar.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
  h.t_start_s = 1.0 / 3.0;
  h.T_world_body_start.linear() =
      Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  h.T_world_body_start.translation() = Eigen::Vector3d(-1.5, 2.25, 1.2);
  return h;
}

// Samples with values a text format would round: thirds, tiny and large numbers.
sensors::SensorStreams TestStreams(double t0_s) {
  sensors::SensorStreams s;
  sensors::ImuSample imu;
  imu.t_s = t0_s + 1.0 / 150.0;
  imu.gyro_radps = {1e-9, -0.1 / 3.0, 1.0 / 7.0};
  imu.accel_mps2 = {0.123456789012345, -9.80665 / 3.0, 9.81};
  imu.q_world_body =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -1, 2).normalized()));
  s.imu = {imu, imu};
  s.imu[1].t_s += 1.0 / 150.0;
  s.servo = {{t0_s + 0.01, 0}, {t0_s + 0.02, 1023}};
  sensors::LidarScan scan;
  scan.t_s = t0_s + 0.003;
  scan.timestamp_ms = (1u << 24) - 1;
  scan.echo_count = 3;
  for (int i = 0; i < sensors::Utm30lx::kSteps * 3; ++i) {
    scan.range_m.push_back(i % 5 == 0 ? 0.0f : 0.023f + i * 0.0171f / 3.0f);
    scan.intensity.push_back(static_cast<uint32_t>(i * 97) & sensors::Utm30lx::kMaxIntensity);
  }
  s.scans = {scan};
  return s;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

// A log of the test header and two batches, finished (with its end record) or not.
std::string WriteTestLog(const test::TempDir& dir, bool finish = true) {
  const std::string path = dir.File("test.nlog");
  io::SensorLogWriter writer(path, TestHeader());
  writer.Add(TestStreams(0.0));
  writer.Add(TestStreams(0.1));
  if (finish) writer.Finish();
  return path;
}

// Where each record starts, from the layout: 8 bytes of magic, then length, kind, payload, CRC.
std::vector<uint64_t> RecordStarts(const std::string& bytes) {
  std::vector<uint64_t> starts;
  uint64_t at = 8;
  while (at + 5 <= bytes.size()) {
    starts.push_back(at);
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + at, 4);  // the host here is little-endian
    at += 4 + 1 + length + 4;
  }
  return starts;
}

void Rewrite(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Reads the whole log; returns the error it ends with, or none.
std::optional<io::SensorLogError> ReadAll(const std::string& path, int* samples = nullptr) {
  try {
    io::SensorLogReader reader(path);
    int n = 0;
    while (reader.Next()) ++n;
    if (samples) *samples = n;
  } catch (const io::SensorLogError& e) {
    return e;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("a sensor log gives back its header and every sample bit for bit, in order", "[log]") {
  test::TempDir dir;
  const std::string path = WriteTestLog(dir);
  io::SensorLogReader reader(path);
  const io::SensorLogHeader want = TestHeader();
  const io::SensorLogHeader& got = reader.header();
  CHECK(got.scenario_yaml == want.scenario_yaml);
  CHECK(got.mount.T_body_hinge.matrix() == want.mount.T_body_hinge.matrix());
  CHECK(got.mount.T_hinge_lidar.matrix() == want.mount.T_hinge_lidar.matrix());
  CHECK(got.mount.axis_hinge == want.mount.axis_hinge);
  CHECK(SameBits(got.t_start_s, want.t_start_s));
  CHECK(got.T_world_body_start.matrix() == want.T_world_body_start.matrix());

  for (double t0 : {0.0, 0.1}) {
    const sensors::SensorStreams s = TestStreams(t0);
    for (const sensors::ImuSample& w : s.imu) {
      const auto r = reader.Next();
      REQUIRE((r && std::holds_alternative<sensors::ImuSample>(*r)));
      const sensors::ImuSample& g = std::get<sensors::ImuSample>(*r);
      CHECK(SameBits(g.t_s, w.t_s));
      CHECK(g.gyro_radps == w.gyro_radps);
      CHECK(g.accel_mps2 == w.accel_mps2);
      CHECK(g.q_world_body.coeffs() == w.q_world_body.coeffs());
    }
    for (const sensors::ServoSample& w : s.servo) {
      const auto r = reader.Next();
      REQUIRE((r && std::holds_alternative<sensors::ServoSample>(*r)));
      CHECK(SameBits(std::get<sensors::ServoSample>(*r).t_s, w.t_s));
      CHECK(std::get<sensors::ServoSample>(*r).position_tick == w.position_tick);
    }
    const auto r = reader.Next();
    REQUIRE((r && std::holds_alternative<sensors::LidarScan>(*r)));
    const sensors::LidarScan& g = std::get<sensors::LidarScan>(*r);
    const sensors::LidarScan& w = s.scans[0];
    CHECK(SameBits(g.t_s, w.t_s));
    CHECK(SameBits(g.step_period_s, w.step_period_s));
    CHECK(g.timestamp_ms == w.timestamp_ms);
    CHECK(g.echo_count == 3);
    CHECK(g.step_count() == sensors::Utm30lx::kSteps);
    CHECK(g.range_m == w.range_m);
    CHECK(g.intensity == w.intensity);
  }
  CHECK_FALSE(reader.Next());
  CHECK_FALSE(reader.Next());  // and stays at its end
}

TEST_CASE("a damaged sensor log is reported at the byte where the damaged record starts", "[log]") {
  test::TempDir dir;
  const std::string path = WriteTestLog(dir);
  const std::string good = test::ReadFile(path);
  const std::vector<uint64_t> starts = RecordStarts(good);
  // header, then per batch 2 IMU, 2 encoder, 1 scan, then the end record
  REQUIRE(starts.size() == 1 + 2 * 5 + 1);
  const uint64_t scan = starts[5], second_imu = starts[2];
  REQUIRE(good.size() == starts.back() + 9);

  SECTION("a flipped bit in a scan's ranges fails its checksum") {
    std::string bad = good;
    bad[scan + 5 + 40] ^= 0x10;
    Rewrite(path, bad);
    const auto e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->offset() == scan);
    CHECK_FALSE(e->truncated());
    CHECK_THAT(e->what(), Contains("test.nlog: byte " + std::to_string(scan) + ": scan record"));
    CHECK_THAT(e->what(), Contains("checksum"));
  }
  SECTION("an unknown kind, and a length no record of its kind has") {
    std::string bad = good;
    bad[second_imu + 4] = 9;
    Rewrite(path, bad);
    auto e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->offset() == second_imu);
    CHECK_THAT(e->what(), Contains("unknown record kind 9"));
    bad = good;
    bad[second_imu + 3] = 0x40;  // a length of about 1 GB
    Rewrite(path, bad);
    e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->offset() == second_imu);
    CHECK_THAT(e->what(), Contains("at most 88"));
  }
  SECTION("a file cut inside a record is a recording stopped early, not a corrupt one") {
    Rewrite(path, good.substr(0, scan + 100));
    int samples = 0;
    auto e = ReadAll(path, &samples);
    REQUIRE(e);
    CHECK(e->truncated());
    CHECK(e->offset() == scan);
    CHECK_THAT(e->what(), Contains("ends inside a scan record"));
  }
  SECTION("a file without its end record is one too") {
    Rewrite(path, good.substr(0, starts.back()));
    const auto e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->truncated());
    CHECK(e->offset() == starts.back());
    CHECK_THAT(e->what(), Contains("without its end record"));
    // The writer leaves such a log when it is not finished.
    const std::string unfinished = WriteTestLog(dir, false);
    CHECK(test::ReadFile(unfinished) == good.substr(0, starts.back()));
  }
  SECTION("bytes after the end record, and a file that is no log") {
    Rewrite(path, good + "x");
    auto e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->offset() == good.size());
    CHECK_THAT(e->what(), Contains("after the end record"));
    Rewrite(path, "seed: 1\n");
    e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->offset() == 0);
    CHECK_THAT(e->what(), Contains("not a nodlab sensor log"));
  }
}

TEST_CASE("a sensor log whose values are impossible is refused at the record that holds them",
          "[log]") {
  test::TempDir dir;
  const std::string path = dir.File("bad.nlog");
  sensors::SensorStreams later = TestStreams(1.0), earlier = TestStreams(0.5);
  {
    io::SensorLogWriter writer(path, TestHeader());
    writer.Add(later);
    writer.Add(earlier);  // the writer records what it is given
    writer.Finish();
  }
  const std::vector<uint64_t> starts = RecordStarts(test::ReadFile(path));
  auto e = ReadAll(path);
  REQUIRE(e);
  CHECK(e->offset() == starts[6]);  // the second batch's first IMU sample
  CHECK_FALSE(e->truncated());
  CHECK_THAT(e->what(), Contains("IMU sample at t=0.506667 s comes after one at t=1.013333 s"));

  later.servo[0].position_tick = 1024;
  later.imu[0].accel_mps2.x() = NAN;
  for (const auto& [streams, what] :
       {std::pair{sensors::SensorStreams{{}, {later.servo[0]}, {}}, "position 1024"},
        std::pair{sensors::SensorStreams{{}, {}, {later.imu[0]}}, "not finite"}}) {
    {
      io::SensorLogWriter writer(path, TestHeader());
      writer.Add(streams);
      writer.Finish();
    }
    e = ReadAll(path);
    REQUIRE(e);
    CHECK(e->offset() == RecordStarts(test::ReadFile(path))[1]);
    CHECK_THAT(e->what(), Contains(what));
  }
}
