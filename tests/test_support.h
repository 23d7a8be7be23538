// Helpers shared by the tests: paths to the source tree and the nodlab binary, scratch folders,
// and running the CLI as a user would.
#pragma once

#include <string>
#include <vector>

namespace nodlab::test {

std::string SourcePath(const std::string& relative);

// A fresh directory under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  // Writes text (or bytes) to name inside the directory and returns the full path.
  std::string Write(const std::string& name, const std::string& content) const;

 private:
  std::string path_;
};

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs build/bin/nodlab with the arguments (each passed as one word).
CliResult RunNodlab(const std::vector<std::string>& args);

std::string ReadFile(const std::string& path);

// Distance from (x, y) along the heading to the walls of that box room, seen from inside.
double BoxRoomDistance(double half_x, double half_y, double x, double y, double heading_rad);

// A box room world: floor at z = 0, walls at |x| = half_x, |y| = half_y, ceiling at z = 3.
std::string BoxRoomWorld(double half_x, double half_y, const std::string& extra_geoms = "");

}  // namespace nodlab::test
