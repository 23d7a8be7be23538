#include "tests/test_support.h"

#include <algorithm>
#include <cmath>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nodlab::test {
namespace fs = std::filesystem;

std::string SourcePath(const std::string& relative) {
  return std::string(NODLAB_SOURCE_DIR) + "/" + relative;
}

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "nodlab-test-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  path_ = tmpl;
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

std::string TempDir::Write(const std::string& name, const std::string& content) const {
  const std::string path = File(name);
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {
std::string Quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}
}  // namespace

CliResult RunNodlab(const std::vector<std::string>& args) {
  TempDir io;
  std::string command = Quote(NODLAB_BINARY);
  for (const std::string& a : args) command += " " + Quote(a);
  command += " >" + Quote(io.File("out")) + " 2>" + Quote(io.File("err")) + " </dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadFile(io.File("out"));
  result.err = ReadFile(io.File("err"));
  return result;
}

double BoxRoomDistance(double half_x, double half_y, double x, double y, double heading_rad) {
  const double dx = std::cos(heading_rad), dy = std::sin(heading_rad);
  double t = 1e9;
  if (dx > 0) t = std::min(t, (half_x - x) / dx);
  if (dx < 0) t = std::min(t, (-half_x - x) / dx);
  if (dy > 0) t = std::min(t, (half_y - y) / dy);
  if (dy < 0) t = std::min(t, (-half_y - y) / dy);
  return t;
}

std::string BoxRoomWorld(double half_x, double half_y, const std::string& extra_geoms) {
  std::ostringstream w;
  w << "<mujoco model=\"box_room\">\n  <compiler angle=\"radian\"/>\n  <worldbody>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"" << half_x + 1 << " " << half_y + 1
    << " 0.1\"/>\n"
    << "    <geom name=\"ceiling\" type=\"box\" size=\"" << half_x << " " << half_y
    << " 0.05\" pos=\"0 0 3.05\"/>\n"
    << "    <geom name=\"wall_east\" type=\"box\" size=\"0.05 " << half_y << " 1.5\" pos=\""
    << half_x + 0.05 << " 0 1.5\"/>\n"
    << "    <geom name=\"wall_west\" type=\"box\" size=\"0.05 " << half_y << " 1.5\" pos=\""
    << -half_x - 0.05 << " 0 1.5\"/>\n"
    << "    <geom name=\"wall_north\" type=\"box\" size=\"" << half_x << " 0.05 1.5\" pos=\"0 "
    << half_y + 0.05 << " 1.5\"/>\n"
    << "    <geom name=\"wall_south\" type=\"box\" size=\"" << half_x << " 0.05 1.5\" pos=\"0 "
    << -half_y - 0.05 << " 1.5\"/>\n"
    << extra_geoms << "  </worldbody>\n</mujoco>\n";
  return w.str();
}

}  // namespace nodlab::test
