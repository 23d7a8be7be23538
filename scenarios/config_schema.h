// Binds the fields of plain config structs to dotted YAML keys ("mission.speed_mps"), with a
// documented default, a type and a valid range per key. One table serves every use: reading a
// scenario file strictly (unknown keys, wrong types and out-of-range values are errors naming the
// file, line and key), applying --set overrides, writing the fully resolved scenario back out, and
// printing the reference of every key.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace YAML {
class Node;
}

namespace nodlab::scenario {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a value came from, for error messages: "scenarios/x.yaml:12" or "--set".
struct Source {
  std::string file;      // empty for a --set override
  int line = 0;          // 1-based
  std::string base_dir;  // relative paths are resolved against it

  std::string Label() const { return file.empty() ? "--set" : file + ":" + std::to_string(line); }
  Source AtLine(int other_line) const { return {file, other_line, base_dir}; }
};

// A problem with one element of a list value, at that element's own line.
class ElementError : public std::runtime_error {
 public:
  ElementError(const std::string& what, int line) : std::runtime_error(what), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

// Dotted key (or "key[i]" for a list element) -> "file:line" or "--set".
using Origins = std::map<std::string, std::string>;

class ConfigSchema {
 public:
  void Number(const std::string& key, double* value, double min, double max,
              const std::string& doc);
  void Integer(const std::string& key, uint64_t* value, uint64_t min, uint64_t max,
               const std::string& doc);
  void Flag(const std::string& key, bool* value, const std::string& doc);
  void Choice(const std::string& key, std::string* value, const std::vector<std::string>& choices,
              const std::string& doc);
  // A file path; relative paths resolve against the scenario file's folder. It must exist.
  void File(const std::string& key, std::string* value, const std::string& doc);
  void Point2(const std::string& key, Eigen::Vector2d* value, double min, double max,
              const std::string& doc);
  void Points3(const std::string& key, std::vector<Eigen::Vector3d>* value, double min, double max,
               const std::string& doc);

  // Reads every known key present in the document; throws ConfigError on the first problem.
  // Remembers the line of each key read, for later errors about its value (LineOf).
  void Read(const YAML::Node& root, const std::string& file, const std::string& base_dir);
  // "key=value", with the value in YAML syntax ("2.5", "[1, 2]", "outdoor").
  void Override(const std::string& assignment, const std::string& base_dir);
  // The current values as a nested YAML document, keys in declaration order.
  std::string ToYaml() const;
  // One line per key: key, type, default (the current value), range and doc.
  std::string Reference() const;
  const Origins& origins() const { return origins_; }

 private:
  struct Field {
    std::string key;
    std::string type;
    std::string range;
    std::string doc;
    // Throws ConfigError with what is wrong; may record the origin of parts ("key[3]").
    std::function<void(const YAML::Node&, const Source&, Origins*)> parse;
    std::function<void(YAML::Node&)> emit;
  };
  void Add(Field field);
  const Field* Find(const std::string& key) const;
  void CheckKnownKeys(const YAML::Node& node, const std::string& prefix,
                      const std::string& file) const;
  void ParseInto(const Field& field, const YAML::Node& value, const Source& source);

  std::vector<Field> fields_;
  Origins origins_;
};

}  // namespace nodlab::scenario
