// The scratch folder: a new private folder named after its prefix under the system's temporary
// directory, gone with everything in it when its owner goes; a move hands it over intact.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "sim/scratch_dir.h"

using nodlab::sim::ScratchDir;
namespace fs = std::filesystem;

TEST_CASE("a scratch folder is new and private, and is removed with its contents") {
  fs::path kept;
  {
    const std::optional<ScratchDir> scratch = ScratchDir::Create("nodlab-scratch-test");
    REQUIRE(scratch);
    kept = scratch->path();
    CHECK(fs::is_directory(kept));
    CHECK(fs::is_empty(kept));
    CHECK(kept.parent_path() == fs::temp_directory_path());
    CHECK(kept.filename().string().rfind("nodlab-scratch-test-", 0) == 0);
    CHECK(kept.filename().string().size() == std::string("nodlab-scratch-test-XXXXXX").size());
    CHECK((fs::status(kept).permissions() & fs::perms::all) == fs::perms::owner_all);
    CHECK(scratch->File("a.txt") == (kept / "a.txt").string());
    std::ofstream(scratch->File("a.txt")) << "x";
    fs::create_directory(kept / "sub");
    std::ofstream((kept / "sub" / "b.txt").string()) << "y";
    const std::optional<ScratchDir> other = ScratchDir::Create("nodlab-scratch-test");
    REQUIRE(other);
    CHECK(other->path() != kept);
  }
  CHECK(!fs::exists(kept));
}

TEST_CASE("a moved scratch folder stays until its new owner goes") {
  std::optional<ScratchDir> first = ScratchDir::Create("nodlab-scratch-test");
  REQUIRE(first);
  const fs::path path = first->path();
  {
    ScratchDir moved(std::move(*first));
    first.reset();  // the moved-from one removes nothing
    CHECK(fs::is_directory(path));
    CHECK(moved.path() == path);
  }
  CHECK(!fs::exists(path));
}

TEST_CASE("a scratch folder that cannot be made is nullopt, for the caller's own error") {
  const char* saved = std::getenv("TMPDIR");
  const std::string restore = saved ? saved : "";
  // A directory where nobody, root included, can make a folder.
  setenv("TMPDIR", "/proc", 1);
  const std::optional<ScratchDir> scratch = ScratchDir::Create("nodlab-scratch-test");
  if (saved) {
    setenv("TMPDIR", restore.c_str(), 1);
  } else {
    unsetenv("TMPDIR");
  }
  CHECK(!scratch);
}
