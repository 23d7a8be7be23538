// Gnuplot as a subprocess: data blocks written exactly, the SVG returned without its prolog and
// with page-unique ids, the same bytes for the same script, and clear errors when gnuplot is
// missing or refuses the script.
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>

#include "metrics/report/gnuplot_figure.h"

using namespace nodlab::metrics::report;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("a data table is written as an inline block, NaN as gnuplot's missing value") {
  DataTable table(3);
  table.AddRow({1.0, 0.5, std::nan("")});
  table.AddBreak();
  table.AddRow({-2.25, 1e-9, 123456789.0});
  CHECK(table.rows() == 2);
  CHECK(table.Block("D") == "$D << EOD\n1 0.5 NaN\n\n-2.25 1e-09 1.234568e+08\nEOD\n");
  CHECK_THROWS_AS(table.AddRow({1.0, 2.0}), std::invalid_argument);
  DataTable coarse(1, 3);
  coarse.AddRow({3.14159});
  CHECK(coarse.Block("C") == "$C << EOD\n3.14\nEOD\n");
}

TEST_CASE("a figure renders to an SVG element with prefixed ids, the same bytes each time") {
  GnuplotFigure figure;
  DataTable line(2);
  for (int i = 0; i <= 10; ++i) line.AddRow({i * 1.0, i * i * 0.1});
  figure.Data("LINE", line);
  figure.Command("set xlabel 'x [m]'");
  figure.Command("plot $LINE using 1:2 with linespoints pt 7 title 'parabola'");
  const std::string svg = figure.RenderSvg(400, 300, "fig1_");
  CHECK_THAT(svg, StartsWith("<svg"));
  CHECK_THAT(svg, Contains("viewBox=\"0 0 400 300\""));
  CHECK_THAT(svg, Contains("x [m]"));
  CHECK_THAT(svg, Contains("parabola"));
  CHECK(svg.find("<?xml") == std::string::npos);
  CHECK(svg.find("<script") == std::string::npos);
  // Every id and every reference to one carries the prefix.
  const std::regex id(R"(id=['"]([^'"]*))"), ref(R"((href=['"]#|url\(#)([^'")]*))");
  int ids = 0, refs = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id); it != std::sregex_iterator();
       ++it, ++ids) {
    CHECK_THAT((*it)[1].str(), StartsWith("fig1_"));
  }
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), ref); it != std::sregex_iterator();
       ++it, ++refs) {
    CHECK_THAT((*it)[2].str(), StartsWith("fig1_"));
  }
  CHECK(ids > 0);
  CHECK(refs > 0);  // the points are <use> references to a marker
  CHECK(figure.RenderSvg(400, 300, "fig1_") == svg);
}

TEST_CASE("a missing gnuplot or a broken script is a GnuplotError that says what to do") {
  GnuplotFigure figure;
  figure.Command("plot x");
  try {
    figure.RenderSvg(400, 300, "f_", "nodlab-no-such-gnuplot");
    FAIL("expected a GnuplotError");
  } catch (const GnuplotError& e) {
    CHECK_THAT(e.what(), Contains("nodlab-no-such-gnuplot: not found on PATH"));
    CHECK_THAT(e.what(), Contains("gnuplot-nox"));
  }
  GnuplotFigure broken;
  broken.Command("plot $NO_SUCH_BLOCK using 1:2");
  try {
    broken.RenderSvg(400, 300, "f_");
    FAIL("expected a GnuplotError");
  } catch (const GnuplotError& e) {
    CHECK_THAT(e.what(), StartsWith("gnuplot failed: "));
    CHECK_THAT(e.what(), Contains("NO_SUCH_BLOCK"));
  }
}
