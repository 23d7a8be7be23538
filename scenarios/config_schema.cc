#include "scenarios/config_schema.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace nodlab::scenario {
namespace {

namespace fs = std::filesystem;

int Line(const YAML::Node& node) { return node.Mark().line + 1; }

// A scalar written as a number or a flag: plain, not quoted and not tagged (seed: "1" is a
// string, and a typed field that took it would hide a mistake).
bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

std::string Text(const YAML::Node& node) {
  if (node.IsScalar() && !IsPlainScalar(node)) return "the string '" + node.Scalar() + "'";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

std::string RangeText(double min, double max) {
  std::ostringstream out;
  out << "[" << min << ", " << max << "]";
  return out.str();
}

double ParseNumber(const YAML::Node& node, double min, double max) {
  double value = 0.0;
  if (!IsPlainScalar(node) || !YAML::convert<double>::decode(node, value) ||
      !std::isfinite(value)) {
    throw ConfigError("expected a number, got " + Text(node));
  }
  if (value < min || value > max) {
    std::ostringstream out;
    out << "must be in " << RangeText(min, max) << ", got " << value;
    throw ConfigError(out.str());
  }
  return value;
}

// The shortest decimal text that reads back to exactly the same double, so scenario.yaml both
// repeats a run bit for bit and reads as a person wrote it ("0.3", not "0.29999999999999999").
YAML::Node ExactNumber(double v) {
  char text[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(text, sizeof(text), "%.*g", precision, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return YAML::Node(std::string(text));
}

template <int N>
Eigen::Matrix<double, N, 1> ParsePoint(const YAML::Node& node, double min, double max) {
  if (!node.IsSequence() || node.size() != N) {
    throw ConfigError(std::string("expected a list of ") + std::to_string(N) + " numbers, got " +
                      Text(node));
  }
  Eigen::Matrix<double, N, 1> p;
  for (int i = 0; i < N; ++i) p(i) = ParseNumber(node[i], min, max);
  return p;
}

template <typename Vector>
YAML::Node FlowList(const Vector& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (int i = 0; i < v.size(); ++i) node.push_back(ExactNumber(v(i)));
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

// Levenshtein distance, for "did you mean" hints on unknown keys.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

void ConfigSchema::Add(Field field) { fields_.push_back(std::move(field)); }

const ConfigSchema::Field* ConfigSchema::Find(const std::string& key) const {
  for (const Field& f : fields_) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

void ConfigSchema::Number(const std::string& key, double* value, double min, double max,
                          const std::string& doc) {
  Add({key, "number", RangeText(min, max), doc,
       [=](const YAML::Node& n, const Source&, Origins*) { *value = ParseNumber(n, min, max); },
       [=](YAML::Node& n) { n = ExactNumber(*value); }});
}

void ConfigSchema::Integer(const std::string& key, uint64_t* value, uint64_t min, uint64_t max,
                           const std::string& doc) {
  Add({key, "integer", "[" + std::to_string(min) + ", " + std::to_string(max) + "]", doc,
       [=](const YAML::Node& n, const Source&, Origins*) {
         uint64_t v = 0;
         if (!IsPlainScalar(n) || n.Scalar().empty() || n.Scalar()[0] == '-' ||
             !YAML::convert<uint64_t>::decode(n, v)) {
           throw ConfigError("expected a non-negative integer, got " + Text(n));
         }
         if (v < min || v > max) {
           throw ConfigError("must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                             "], got " + std::to_string(v));
         }
         *value = v;
       },
       [=](YAML::Node& n) { n = *value; }});
}

void ConfigSchema::Flag(const std::string& key, bool* value, const std::string& doc) {
  Add({key, "bool", "true|false", doc,
       [=](const YAML::Node& n, const Source&, Origins*) {
         bool v = false;
         if (!IsPlainScalar(n) || !YAML::convert<bool>::decode(n, v)) {
           throw ConfigError("expected true or false, got " + Text(n));
         }
         *value = v;
       },
       [=](YAML::Node& n) { n = *value; }});
}

void ConfigSchema::Choice(const std::string& key, std::string* value,
                          const std::vector<std::string>& choices, const std::string& doc) {
  std::string joined;
  for (const std::string& c : choices) joined += (joined.empty() ? "" : "|") + c;
  Add({key, "choice", joined, doc,
       [=](const YAML::Node& n, const Source&, Origins*) {
         if (!n.IsScalar() ||
             std::find(choices.begin(), choices.end(), n.Scalar()) == choices.end()) {
           throw ConfigError("expected one of " + joined + ", got " + Text(n));
         }
         *value = n.Scalar();
       },
       [=](YAML::Node& n) { n = *value; }});
}

void ConfigSchema::File(const std::string& key, std::string* value, const std::string& doc) {
  Add({key, "path", "existing file", doc,
       [=](const YAML::Node& n, const Source& source, Origins*) {
         if (!n.IsScalar() || n.Scalar().empty())
           throw ConfigError("expected a file path, got " + Text(n));
         const fs::path path = (fs::path(source.base_dir) / n.Scalar()).lexically_normal();
         if (!fs::is_regular_file(path)) throw ConfigError("no such file '" + path.string() + "'");
         *value = path.string();
       },
       [=](YAML::Node& n) { n = *value; }});
}

void ConfigSchema::Point2(const std::string& key, Eigen::Vector2d* value, double min, double max,
                          const std::string& doc) {
  Add({key, "[x, y]", RangeText(min, max), doc,
       [=](const YAML::Node& n, const Source&, Origins*) { *value = ParsePoint<2>(n, min, max); },
       [=](YAML::Node& n) { n = FlowList(*value); }});
}

void ConfigSchema::Points3(const std::string& key, std::vector<Eigen::Vector3d>* value, double min,
                           double max, const std::string& doc) {
  Add({key, "[[x, y, z], ...]", RangeText(min, max), doc,
       [=](const YAML::Node& n, const Source& source, Origins* origins) {
         if (!n.IsSequence()) throw ConfigError("expected a list of [x, y, z], got " + Text(n));
         std::vector<Eigen::Vector3d> points;
         for (size_t i = 0; i < n.size(); ++i) {
           const std::string item = "[" + std::to_string(i) + "]";
           try {
             points.push_back(ParsePoint<3>(n[i], min, max));
           } catch (const ConfigError& e) {
             throw ElementError(item + ": " + e.what(), Line(n[i]));
           }
           (*origins)[key + item] = source.AtLine(Line(n[i])).Label();
         }
         *value = points;
       },
       [=](YAML::Node& n) {
         n = YAML::Node(YAML::NodeType::Sequence);
         for (const Eigen::Vector3d& p : *value) n.push_back(FlowList(p));
       }});
}

void ConfigSchema::ParseInto(const Field& field, const YAML::Node& value, const Source& source) {
  try {
    field.parse(value, source, &origins_);
  } catch (const ElementError& e) {
    // List elements name themselves: "mission.waypoints_m[3]: ...".
    throw ConfigError(source.AtLine(e.line()).Label() + ": " + field.key + e.what());
  } catch (const ConfigError& e) {
    throw ConfigError(source.Label() + ": " + field.key + ": " + e.what());
  }
  origins_[field.key] = source.Label();
}

void ConfigSchema::CheckKnownKeys(const YAML::Node& node, const std::string& prefix,
                                  const std::string& file) const {
  // yaml-cpp keeps the first of two equal keys and drops the second without a word.
  std::map<std::string, int> first_line;
  for (const auto& entry : node) {
    const std::string key = prefix + entry.first.as<std::string>();
    const std::string where = file + ":" + std::to_string(Line(entry.first)) + ": ";
    const auto [seen, fresh] = first_line.emplace(key, Line(entry.first));
    if (!fresh) {
      throw ConfigError(where + key + ": given twice (first at line " +
                        std::to_string(seen->second) + ")");
    }
    if (Find(key)) continue;
    const bool is_section = std::any_of(fields_.begin(), fields_.end(), [&](const Field& f) {
      return f.key.compare(0, key.size() + 1, key + ".") == 0;
    });
    if (is_section) {
      if (!entry.second.IsMap())
        throw ConfigError(where + key + ": expected a section of keys, got " + Text(entry.second));
      CheckKnownKeys(entry.second, key + ".", file);
      continue;
    }
    std::string hint;
    size_t best = 4;
    for (const Field& f : fields_) {
      const size_t d = EditDistance(key, f.key);
      if (d < best) best = d, hint = " (did you mean '" + f.key + "'?)";
    }
    throw ConfigError(where + "unknown key '" + key + "'" + hint);
  }
}

void ConfigSchema::Read(const YAML::Node& root, const std::string& file,
                        const std::string& base_dir) {
  if (root.IsNull()) return;
  if (!root.IsMap()) throw ConfigError(file + ": expected a mapping of scenario keys");
  CheckKnownKeys(root, "", file);
  for (const Field& field : fields_) {
    YAML::Node node = root;
    std::stringstream parts(field.key);
    std::string part;
    bool found = true;
    while (found && std::getline(parts, part, '.')) {
      const YAML::Node child = node[part];
      if (!child.IsDefined())
        found = false;
      else
        node.reset(child);
    }
    if (found) ParseInto(field, node, {file, Line(node), base_dir});
  }
}

void ConfigSchema::Override(const std::string& assignment, const std::string& base_dir) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + assignment + ": expected KEY=VALUE");
  }
  const std::string key = assignment.substr(0, eq);
  const Field* field = Find(key);
  if (!field) throw ConfigError("--set " + key + ": unknown key");
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + key + ": not a YAML value: " + e.msg);
  }
  ParseInto(*field, value, {"", 0, base_dir});
}

std::string ConfigSchema::ToYaml() const {
  YAML::Node root(YAML::NodeType::Map);
  for (const Field& field : fields_) {
    YAML::Node node = root;
    std::stringstream parts(field.key);
    std::string part;
    std::vector<std::string> path;
    while (std::getline(parts, part, '.')) path.push_back(part);
    for (size_t i = 0; i + 1 < path.size(); ++i) node.reset(node[path[i]]);
    YAML::Node leaf = node[path.back()];
    field.emit(leaf);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string ConfigSchema::Reference() const {
  std::ostringstream out;
  for (const Field& field : fields_) {
    YAML::Node value;
    field.emit(value);
    YAML::Emitter text;
    text << YAML::Flow << value;
    out << field.key << " (" << field.type << ", " << field.range << ", default " << text.c_str()
        << ")\n    " << field.doc << "\n";
  }
  return out.str();
}

}  // namespace nodlab::scenario
