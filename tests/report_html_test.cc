// The report page's parts: base64 against RFC 4648's vectors, HTML escaping, the summary rows'
// formatting and verdicts, and the page's self-contained structure.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "metrics/report/base64.h"
#include "metrics/report/report_html.h"
#include "metrics/report/summary_table.h"

using namespace nodlab;
using namespace nodlab::metrics::report;
using Catch::Matchers::Contains;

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

  const std::optional<metrics::RunMetrics> none;
  CHECK(DriftVerdict(none) == Verdict::kNotAvailable);
  CHECK_THAT(DriftExplanation(none, "indoor"), Contains("no metrics.json"));
  for (const TableRow& row : AccuracyRows(none)) {
    CHECK(row.value == "not available");
    CHECK(!row.verdict);
  }

  // SLAM off: metrics.json without a trajectory.
  std::optional<metrics::RunMetrics> m = metrics::RunMetrics{};
  m->environment = "indoor";
  m->drift_target_pct = 1.0;
  CHECK(DriftVerdict(m) == Verdict::kNotAvailable);
  CHECK(DriftExplanation(m, "indoor") ==
        "Drift not available: metrics.json has no loop_closure_drift_pct.");
  CHECK(AccuracyRows(m).front().target == "≤ 1.00 %");

  metrics::TrajectoryMetrics t;
  t.loop_closure_drift_pct = 1.234;
  t.path_length_m = 119.27;
  t.end_error_m = 1.4718;
  t.ate_rmse_aligned_m = std::nan("");  // null in metrics.json: not computed
  t.pass = false;
  m->trajectory = t;
  CHECK(DriftVerdict(m) == Verdict::kFail);
  CHECK(DriftExplanation(m, "indoor") ==
        "Loop-closure drift 1.23 % of the path (119.3 m flown, end error 1.472 m); indoor target "
        "1.00 %.");
  const TableRow drift = AccuracyRows(m).front();
  CHECK(drift.value == "1.23 %");
  CHECK(drift.target == "≤ 1.00 %");
  REQUIRE(drift.verdict);
  CHECK(*drift.verdict == Verdict::kFail);
  const std::vector<TableRow> rows = AccuracyRows(m);
  const auto aligned = std::find_if(rows.begin(), rows.end(), [](const TableRow& row) {
    return row.quantity == "ATE RMSE, after rigid alignment";
  });
  REQUIRE(aligned != rows.end());
  CHECK(aligned->value == "not available");
  CHECK(rows[1].value == "1.472 m");  // end position error
  m->trajectory->pass = true;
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
