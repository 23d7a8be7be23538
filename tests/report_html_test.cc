// The report page's parts: base64 against RFC 4648's vectors, HTML escaping, the summary rows'
// formatting and verdicts, the page's self-contained structure, and all-or-nothing writing.
#include <catch2/catch.hpp>

#include <filesystem>

#include "metrics/report/atomic_file.h"
#include "metrics/report/base64.h"
#include "metrics/report/report_html.h"
#include "metrics/report/summary_table.h"
#include "tests/test_support.h"

using namespace nodlab;
using namespace nodlab::metrics::report;
using Catch::Matchers::Contains;

namespace fs = std::filesystem;

TEST_CASE("base64 matches RFC 4648's test vectors") {
  CHECK(Base64Encode("") == "");
  CHECK(Base64Encode("f") == "Zg==");
  CHECK(Base64Encode("fo") == "Zm8=");
  CHECK(Base64Encode("foo") == "Zm9v");
  CHECK(Base64Encode("foob") == "Zm9vYg==");
  CHECK(Base64Encode("fooba") == "Zm9vYmE=");
  CHECK(Base64Encode("foobar") == "Zm9vYmFy");
  CHECK(Base64Encode(std::string("\xff\x00\xfe", 3)) == "/wD+");
}

TEST_CASE("text is escaped for HTML") {
  CHECK(EscapeHtml("<a href=\"x\">R&D</a>") == "&lt;a href=&quot;x&quot;&gt;R&amp;D&lt;/a&gt;");
}

TEST_CASE("the summary formats values with units and says 'not available' for missing ones") {
  CHECK(FormatValue(0.12345, 2, "m") == "0.12 m");
  CHECK(FormatValue(3.0, 0, "") == "3");
  CHECK(FormatValue(std::nullopt, 2, "m") == "not available");

  RunMetrics none;
  CHECK(DriftVerdict(none) == Verdict::kNotAvailable);
  CHECK_THAT(DriftExplanation(none, "indoor"), Contains("no metrics.json"));
  for (const TableRow& row : AccuracyRows(none)) {
    CHECK(row.value == "not available");
    CHECK(!row.verdict);
  }

  RunMetrics m;
  m.file_present = true;
  m.values = {{"loop_closure_drift_pct", 1.234},
              {"drift_target_pct", 1.0},
              {"path_length_m", 119.27},
              {"end_error_m", 1.4718}};
  m.pass = false;
  CHECK(DriftVerdict(m) == Verdict::kFail);
  CHECK(DriftExplanation(m, "indoor") ==
        "Loop-closure drift 1.23 % of the path (119.3 m flown, end error 1.472 m); indoor target "
        "1.00 %.");
  const TableRow drift = AccuracyRows(m).front();
  CHECK(drift.value == "1.23 %");
  CHECK(drift.target == "≤ 1.00 %");
  REQUIRE(drift.verdict);
  CHECK(*drift.verdict == Verdict::kFail);
  m.pass = true;
  CHECK(DriftVerdict(m) == Verdict::kPass);
}

TEST_CASE("the page is self-contained: inline style and SVG, the PNG as a data URI, no script") {
  ReportHtml page("Drift report: <loop>", "world x.xml");
  page.AddVerdict(Verdict::kPass, "fine");
  page.AddTable("Accuracy", {{"drift", "0.50 %", "≤ 1.00 %", Verdict::kPass}});
  page.AddFigure("Plot", "<svg viewBox=\"0 0 10 10\"></svg>", "a caption");
  page.AddUnavailable("Missing plot", "no metrics.json");
  page.AddPng("Render", "foobar", "the vehicle");
  const std::string html = page.Render();
  CHECK_THAT(html, Contains("<title>Drift report: &lt;loop&gt;</title>"));
  CHECK_THAT(html, Contains("<style>"));
  CHECK_THAT(html, Contains("<div class=\"verdict pass\">PASS</div>"));
  CHECK_THAT(html, Contains("<svg viewBox=\"0 0 10 10\"></svg>"));
  CHECK_THAT(html, Contains("src=\"data:image/png;base64,Zm9vYmFy\""));
  CHECK_THAT(html, Contains("not available: no metrics.json"));
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("http://") == std::string::npos);
  CHECK(html.find("https://") == std::string::npos);
}

TEST_CASE("a file is written whole or not at all") {
  test::TempDir dir;
  const std::string path = dir.File("report.html");
  WriteFileAtomically(path, "first version, longer than the second");
  WriteFileAtomically(path, "second");
  CHECK(test::ReadFile(path) == "second");
  CHECK_THROWS_WITH(WriteFileAtomically(dir.File("no/such/folder/report.html"), "x"),
                    Contains("no/such/folder/report.html: cannot create"));
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    CHECK(entry.path().filename() == "report.html");  // no temporary left behind
    ++entries;
  }
  CHECK(entries == 1);
}
