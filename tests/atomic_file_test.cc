// All-or-nothing writing (io::WriteFileAtomically): afterwards the file is the new content whole,
// or the old one untouched, and no temporary file is left, however the write fails.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "tests/test_support.h"

using namespace nodlab;
using Catch::Matchers::Contains;

namespace fs = std::filesystem;

namespace {

// The names in the folder, to see that nothing beside the target was left.
std::vector<std::string> Entries(const test::TempDir& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

}  // namespace

TEST_CASE("a file is written whole or not at all") {
  test::TempDir dir;
  const std::string path = dir.File("report.html");
  io::WriteFileAtomically(path, "first version, longer than the second");
  io::WriteFileAtomically(path, "second");
  CHECK(test::ReadFile(path) == "second");
  CHECK_THROWS_WITH(io::WriteFileAtomically(dir.File("no/such/folder/report.html"), "x"),
                    Contains("no/such/folder/report.html: cannot create"));
  CHECK(Entries(dir) == std::vector<std::string>{"report.html"});
  // Readable by all like the run's other files, whatever the temporary file's mode was.
  CHECK(fs::status(path).permissions() == (fs::perms::owner_read | fs::perms::owner_write |
                                           fs::perms::group_read | fs::perms::others_read));
}

TEST_CASE("a file another library writes goes to a temporary beside it and is renamed") {
  test::TempDir dir;
  const std::string path = dir.Write("map.pcd", "old");
  std::string temporary_seen;
  io::WriteFileAtomically(path, [&](const std::string& temporary) {
    temporary_seen = temporary;
    CHECK(test::ReadFile(path) == "old");  // untouched until the new file is complete
    std::ofstream(temporary) << "new";
  });
  CHECK(temporary_seen.rfind(path + ".tmp-", 0) == 0);
  CHECK(test::ReadFile(path) == "new");
  CHECK(Entries(dir) == std::vector<std::string>{"map.pcd"});
}

TEST_CASE("a writer that fails half-way leaves the old file and no temporary") {
  test::TempDir dir;
  const std::string path = dir.Write("map.pcd", "old");
  std::string temporary_seen;
  CHECK_THROWS_WITH(io::WriteFileAtomically(path,
                                            [&](const std::string& temporary) {
                                              temporary_seen = temporary;
                                              std::ofstream(temporary) << "half of it";
                                              throw std::runtime_error("disk full");
                                            }),
                    "disk full");
  CHECK(!temporary_seen.empty());
  CHECK(!fs::exists(temporary_seen));
  CHECK(test::ReadFile(path) == "old");
  CHECK(Entries(dir) == std::vector<std::string>{"map.pcd"});

  // A new file that fails is not there at all.
  CHECK_THROWS(io::WriteFileAtomically(dir.File("new.pcd"), [](const std::string& temporary) {
    std::ofstream(temporary) << "half";
    throw std::runtime_error("cut short");
  }));
  CHECK(Entries(dir) == std::vector<std::string>{"map.pcd"});
}
