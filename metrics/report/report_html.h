// One self-contained HTML page: inline CSS, figures as inline SVG, pictures as base64 data URIs.
// Nothing is fetched from the network and no script runs, so the file opens anywhere and can be
// mailed or archived on its own.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace nodlab::metrics::report {

enum class Verdict { kPass, kFail, kNotAvailable };

struct TableRow {
  std::string quantity;
  std::string value;   // with its unit, or "not available"
  std::string target;  // empty when the quantity has none
  std::optional<Verdict> verdict;
};

class ReportHtml {
 public:
  // title: the page's <title> and heading; subtitle: a line of context under it.
  ReportHtml(std::string title, std::string subtitle);

  // The large PASS / FAIL / NOT AVAILABLE banner with a line explaining it.
  void AddVerdict(Verdict verdict, const std::string& explanation);
  void AddTable(const std::string& heading, const std::vector<TableRow>& rows);
  // svg: an <svg> element (ids unique on the page).
  void AddFigure(const std::string& heading, const std::string& svg, const std::string& caption);
  // A section whose figure could not be drawn, saying why.
  void AddUnavailable(const std::string& heading, const std::string& reason);
  void AddPng(const std::string& heading, const std::string& png_bytes, const std::string& caption);

  std::string Render() const;

 private:
  std::string title_, subtitle_;
  std::string body_;
};

// Text with &, <, >, " escaped for HTML.
std::string EscapeHtml(const std::string& text);

}  // namespace nodlab::metrics::report
