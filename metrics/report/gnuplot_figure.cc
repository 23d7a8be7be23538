#include "metrics/report/gnuplot_figure.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/scratch_dir.h"

extern char** environ;

namespace nodlab::metrics::report {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string FirstLine(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t^") != std::string::npos) return line;
  }
  return "no message";
}

// Runs `program script` with stdout and stderr to files; returns the exit status.
int Spawn(const std::string& program, const std::string& script, const std::string& out,
          const std::string& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::string arg0 = program, arg1 = script;
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error == ENOENT) {
    throw GnuplotError(program + ": not found on PATH; the report's plots need gnuplot " +
                       "(apt-get install gnuplot-nox, or scripts/setup.sh)");
  }
  if (spawn_error != 0) {
    throw GnuplotError(program + ": cannot start: " + std::strerror(spawn_error));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw GnuplotError(program + ": lost the process");
  }
  return status;
}

void ReplaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// Inline SVGs share the page's id space: gnuplot names its markers and groups the same in every
// figure, so each figure's ids and references get their own prefix.
std::string PrefixIds(std::string svg, const std::string& prefix) {
  for (const char* q : {"'", "\""}) {
    ReplaceAll(svg, std::string("id=") + q, std::string("id=") + q + prefix);
    ReplaceAll(svg, std::string("href=") + q + "#", std::string("href=") + q + "#" + prefix);
  }
  ReplaceAll(svg, "url(#", "url(#" + prefix);
  return svg;
}

}  // namespace

void DataTable::AddRow(const std::vector<double>& row) {
  if (static_cast<int>(row.size()) != columns_) {
    throw std::invalid_argument("DataTable: a row of " + std::to_string(row.size()) +
                                " values in a table of " + std::to_string(columns_) + " columns");
  }
  char number[32];
  const char* separator = "";
  for (double v : row) {
    if (std::isfinite(v)) {
      std::snprintf(number, sizeof(number), "%s%.*g", separator, digits_, v);
    } else {
      std::snprintf(number, sizeof(number), "%sNaN", separator);
    }
    text_ += number;
    separator = " ";
  }
  text_ += '\n';
  ++rows_;
}

void DataTable::AddBreak() { text_ += '\n'; }

std::string DataTable::Block(const std::string& name) const {
  return "$" + name + " << EOD\n" + text_ + "EOD\n";
}

void GnuplotFigure::Data(const std::string& name, const DataTable& table) {
  script_ += table.Block(name);
}

void GnuplotFigure::Command(const std::string& line) { script_ += line + "\n"; }

std::string GnuplotFigure::RenderSvg(int width_px, int height_px, const std::string& id_prefix,
                                     const std::string& program) const {
  // The script and gnuplot's output, removed with the folder.
  const std::optional<sim::ScratchDir> scratch = sim::ScratchDir::Create("nodlab-gnuplot");
  if (!scratch) throw GnuplotError("cannot create a temporary folder");
  const std::string script_path = scratch->File("figure.gp");
  {
    std::ofstream script(script_path, std::ios::binary);
    // No `mouse` option: the SVG carries no JavaScript. `dynamic` lets the page scale it.
    script << "set terminal svg size " << width_px << "," << height_px
           << " dynamic enhanced font \"sans,12\" background \"white\"\n"
           << "set encoding utf8\n"
           << script_ << "unset output\n";
    if (!script) throw GnuplotError(script_path + ": cannot write the gnuplot script");
  }
  const std::string out = scratch->File("figure.svg"), err = scratch->File("stderr.txt");
  const int status = Spawn(program, script_path, out, err);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw GnuplotError(program + " failed: " + FirstLine(ReadAll(err)));
  }
  std::string svg = ReadAll(out);
  const size_t start = svg.find("<svg");
  if (start == std::string::npos || svg.find("</svg>") == std::string::npos) {
    throw GnuplotError(program + " wrote no SVG: " + FirstLine(ReadAll(err)));
  }
  return PrefixIds(svg.substr(start), id_prefix);
}

std::string GnuplotQuote(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace nodlab::metrics::report
