// A private temporary folder, removed with its contents when it goes out of scope: where the
// world loader writes the model it generates and the report has gnuplot write its figures.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace nodlab::sim {

class ScratchDir {
 public:
  // A new folder "<system temporary directory>/<prefix>-XXXXXX" (mkdtemp: mode 0700, a fresh
  // name); nullopt when it cannot be created, for the caller to say so in its own error.
  static std::optional<ScratchDir> Create(const std::string& prefix);

  ScratchDir(ScratchDir&& other) noexcept;
  ScratchDir& operator=(ScratchDir&&) = delete;
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir();

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the folder.
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  explicit ScratchDir(std::filesystem::path path) : path_(std::move(path)) {}

  std::filesystem::path path_;  // empty once moved from
};

}  // namespace nodlab::sim
