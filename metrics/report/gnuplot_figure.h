// One gnuplot figure as SVG text: a script with its data inline (`$NAME << EOD` blocks), run
// through Debian's gnuplot (gnuplot-nox) with the svg terminal in a subprocess. Gnuplot's output
// for the same script is byte-identical from run to run, so a report built from it is too.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace nodlab::metrics::report {

// Gnuplot is missing, failed on the script, or wrote no SVG.
class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Rows of numbers for one inline data block; NaN is written as gnuplot's missing value "NaN".
class DataTable {
 public:
  explicit DataTable(int columns, int significant_digits = 7)
      : columns_(columns), digits_(significant_digits) {}
  // Throws std::invalid_argument unless the row has `columns` values.
  void AddRow(const std::vector<double>& row);
  // An empty line: gnuplot starts a new scan (row of an image, or a break in a line).
  void AddBreak();
  size_t rows() const { return rows_; }
  // "$NAME << EOD\n...\nEOD\n", numbers in the C locale.
  std::string Block(const std::string& name) const;

 private:
  int columns_;
  int digits_;
  size_t rows_ = 0;
  std::string text_;
};

class GnuplotFigure {
 public:
  void Data(const std::string& name, const DataTable& table);
  // One line of gnuplot commands (no terminal or output: RenderSvg sets those).
  void Command(const std::string& line);
  const std::string& script() const { return script_; }

  // Runs `program` (found on PATH) on the script with a canvas of that size and returns the <svg>
  // element without its XML prolog. Every id in it is prefixed with id_prefix, so several figures
  // can share one HTML page.
  std::string RenderSvg(int width_px, int height_px, const std::string& id_prefix,
                        const std::string& program = "gnuplot") const;

 private:
  std::string script_;
};

// Quotes text for a gnuplot string literal ("..."), escaping backslashes and quotes.
std::string GnuplotQuote(const std::string& text);

}  // namespace nodlab::metrics::report
