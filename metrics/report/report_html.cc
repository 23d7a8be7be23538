#include "metrics/report/report_html.h"

#include <utility>

#include "metrics/report/base64.h"

namespace nodlab::metrics::report {
namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px auto; max-width: 1100px; color: #222;
       background: #fff; }
h1 { font-size: 26px; margin-bottom: 4px; }
h2 { font-size: 19px; margin-top: 32px; border-bottom: 1px solid #ccc; padding-bottom: 3px; }
.subtitle { color: #555; margin-top: 0; }
.verdict { font-size: 44px; font-weight: bold; padding: 10px 22px; display: inline-block;
           border-radius: 6px; color: #fff; letter-spacing: 2px; }
.verdict.pass { background: #2e7d32; }
.verdict.fail { background: #c62828; }
.verdict.na { background: #757575; font-size: 30px; }
.explanation { font-size: 17px; margin: 8px 0 0 0; }
table { border-collapse: collapse; min-width: 640px; }
th, td { text-align: left; padding: 4px 14px 4px 6px; border-bottom: 1px solid #e3e3e3; }
th { background: #f2f2f2; }
td.value { font-variant-numeric: tabular-nums; }
td.pass { color: #2e7d32; font-weight: bold; }
td.fail { color: #c62828; font-weight: bold; }
td.na, .unavailable { color: #888; }
figure { margin: 8px 0; }
figure svg { width: 100%; height: auto; display: block; }
figure svg image { image-rendering: pixelated; }
figure img { max-width: 100%; display: block; border: 1px solid #ccc; }
figcaption { color: #555; font-size: 14px; margin-top: 4px; }
)";

const char* VerdictClass(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "pass";
    case Verdict::kFail:
      return "fail";
    case Verdict::kNotAvailable:
      return "na";
  }
  return "na";
}

const char* VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kNotAvailable:
      return "NOT AVAILABLE";
  }
  return "NOT AVAILABLE";
}

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

ReportHtml::ReportHtml(std::string title, std::string subtitle)
    : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void ReportHtml::AddVerdict(Verdict verdict, const std::string& explanation) {
  body_ += "<section class=\"summary\">\n<div class=\"verdict " +
           std::string(VerdictClass(verdict)) + "\">" + VerdictText(verdict) +
           "</div>\n<p class=\"explanation\">" + EscapeHtml(explanation) + "</p>\n</section>\n";
}

void ReportHtml::AddTable(const std::string& heading, const std::vector<TableRow>& rows) {
  body_ += "<h2>" + EscapeHtml(heading) + "</h2>\n<table>\n";
  body_ += "<tr><th>quantity</th><th>value</th><th>target</th><th></th></tr>\n";
  for (const TableRow& row : rows) {
    const bool na = row.value == "not available";
    body_ += "<tr><td>" + EscapeHtml(row.quantity) + "</td><td class=\"value" + (na ? " na" : "") +
             "\">" + EscapeHtml(row.value) + "</td><td>" + EscapeHtml(row.target) + "</td>";
    if (row.verdict) {
      body_ += "<td class=\"" + std::string(VerdictClass(*row.verdict)) + "\">" +
               VerdictText(*row.verdict) + "</td>";
    } else {
      body_ += "<td></td>";
    }
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void ReportHtml::AddFigure(const std::string& heading, const std::string& svg,
                           const std::string& caption) {
  body_ += "<h2>" + EscapeHtml(heading) + "</h2>\n<figure>\n" + svg + "\n<figcaption>" +
           EscapeHtml(caption) + "</figcaption>\n</figure>\n";
}

void ReportHtml::AddUnavailable(const std::string& heading, const std::string& reason) {
  body_ += "<h2>" + EscapeHtml(heading) +
           "</h2>\n<p class=\"unavailable\">not available: " + EscapeHtml(reason) + "</p>\n";
}

void ReportHtml::AddPng(const std::string& heading, const std::string& png_bytes,
                        const std::string& caption) {
  body_ += "<h2>" + EscapeHtml(heading) + "</h2>\n<figure>\n<img alt=\"" + EscapeHtml(caption) +
           "\" src=\"data:image/png;base64," + Base64Encode(png_bytes) + "\">\n<figcaption>" +
           EscapeHtml(caption) + "</figcaption>\n</figure>\n";
}

std::string ReportHtml::Render() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         // An empty icon: a browser asks for none over the network or the file system.
         "<link rel=\"icon\" href=\"data:,\">\n<title>" +
         EscapeHtml(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
         EscapeHtml(title_) + "</h1>\n<p class=\"subtitle\">" + EscapeHtml(subtitle_) + "</p>\n" +
         body_ + "</body>\n</html>\n";
}

}  // namespace nodlab::metrics::report
