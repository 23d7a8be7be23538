// The run's PCD files (io/point_cloud_file.h): what WritePcd writes reads back float-exact, empty
// clouds and other writers' files (ASCII, extra fields, NaN points) read, and a missing or
// corrupt file is one error naming it; a cloud that cannot be written leaves nothing behind.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <vector>

#include "io/point_cloud_file.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;
using Eigen::Vector3d;

namespace fs = std::filesystem;

namespace {

Vector3d AsFloat(const Vector3d& p) { return p.cast<float>().cast<double>(); }

std::string AsciiPcd(const std::string& fields, int points, const std::string& rows) {
  const std::string n = std::to_string(points);
  std::string sizes, types, counts;
  for (size_t at = 0; at != std::string::npos; at = fields.find(' ', at + 1)) {
    sizes += " 4";
    types += " F";
    counts += " 1";
  }
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE" + sizes + "\nTYPE" + types +
         "\nCOUNT" + counts + "\nWIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n +
         "\nDATA ascii\n" + rows;
}

}  // namespace

TEST_CASE("a point cloud reads back as written, to float precision, in binary x y z") {
  test::TempDir dir;
  const std::vector<Vector3d> points = {{0.1, -3.25, 1000.0 / 3.0}, {-7.5e-4, 12.0, -0.3}};
  const std::string path = dir.File("map.pcd");
  io::WritePcd(path, points);
  const std::string bytes = test::ReadFile(path);
  CHECK_THAT(bytes, Contains("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"));
  CHECK_THAT(bytes, Contains("POINTS 2\n"));
  REQUIRE(bytes.find("DATA binary\n") != std::string::npos);
  CHECK(bytes.size() - (bytes.find("DATA binary\n") + 12) == 2 * 3 * sizeof(float));
  const std::vector<Vector3d> back = io::ReadPcd(path);
  REQUIRE(back.size() == 2);
  for (size_t i = 0; i < points.size(); ++i) CHECK(back[i] == AsFloat(points[i]));
}

TEST_CASE("an empty cloud is a valid empty file") {
  test::TempDir dir;
  io::WritePcd(dir.File("map.pcd"), {});
  CHECK_THAT(test::ReadFile(dir.File("map.pcd")), Contains("POINTS 0\n"));
  CHECK(io::ReadPcd(dir.File("map.pcd")).empty());
}

TEST_CASE("another writer's cloud reads as its x y z: other fields ignored, NaN points dropped") {
  test::TempDir dir;
  const std::string path = dir.Write(
      "sweep.pcd",
      AsciiPcd("x y z intensity t", 3, "1 2 3 100 0.01\nnan nan nan 0 0.02\n-4 5.5 -6 80 0.03\n"));
  const std::vector<Vector3d> points = io::ReadPcd(path);
  REQUIRE(points.size() == 2);
  CHECK(points[0] == Vector3d(1, 2, 3));
  CHECK(points[1] == Vector3d(-4, 5.5, -6));
}

TEST_CASE("a missing, corrupt or cut-short PCD is one error naming the file") {
  test::TempDir dir;
  const std::string missing = dir.File("none.pcd");
  CHECK_THROWS_WITH(io::ReadPcd(missing), missing + ": not a readable PCD point cloud");
  // Any text is a cloud of no fields to PCL's header reader.
  const std::string text = dir.Write("text.pcd", "not a point cloud\n");
  CHECK_THROWS_WITH(io::ReadPcd(text), text + ": not a readable PCD point cloud");
  const std::string no_z = dir.Write("xy.pcd", AsciiPcd("x y", 1, "1 2\n"));
  CHECK_THROWS_WITH(io::ReadPcd(no_z), no_z + ": not a readable PCD point cloud");
  // A whole binary cloud with its last half cut off.
  const std::string cut = dir.File("cut.pcd");
  io::WritePcd(cut, std::vector<Vector3d>(100, Vector3d(1, 2, 3)));
  const std::string bytes = test::ReadFile(cut);
  dir.Write("cut.pcd", bytes.substr(0, bytes.size() - 600));
  CHECK_THROWS_WITH(io::ReadPcd(cut), cut + ": not a readable PCD point cloud");
}

TEST_CASE("a cloud that cannot be written is named and leaves nothing") {
  test::TempDir dir;
  const std::string path = dir.File("no/such/folder/map.pcd");
  CHECK_THROWS_WITH(io::WritePcd(path, {Vector3d(1, 2, 3)}), Contains(path + ": cannot create"));
  CHECK(fs::is_empty(dir.path()));
}
