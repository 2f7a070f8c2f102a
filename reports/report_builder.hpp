// Writes the HTML report: one self-contained file (uPlot, styles, script,
// data and frames inline) that opens offline from disk. Layout in
// assets/report/report.html; every string from a model or result file is
// HTML-escaped, the data block is JSON with '<' escaped.
#pragma once

#include "reports/paper_tables.hpp"
#include "reports/report_input.hpp"

#include <string>

namespace tensegrity::reports {

struct ReportAssets {
  std::string page_template;  // assets/report/report.html
  std::string report_css;     // assets/report/report.css
  std::string report_js;      // assets/report/report.js
  std::string uplot_js;       // node_modules/uplot/dist/uPlot.iife.min.js
  std::string uplot_css;      // node_modules/uplot/dist/uPlot.min.css
  PaperTables paper;          // assets/paper-tables/*.csv
};

// Reads the assets of the source tree `source_dir`. Throws std::runtime_error
// naming the missing file; a missing uPlot names the command that installs it.
ReportAssets load_assets(const std::string& source_dir);

struct BuildOptions {
  int key_frames = 4;          // still frames shown per animated case
  int max_player_frames = 150; // frames of a longer sequence are skipped evenly
  // Frames inline (data: URIs, one file to mail) or linked by relative URL
  // from the report's folder (a small report that travels with its output
  // folder, as `tensegrity paper` writes it). The model picture is always inline.
  enum class Frames { Inline, Link } frames = Frames::Inline;
  std::string report_dir = ".";  // folder of the report file (for Link)
};

std::string build_report_html(const ReportInput& in, const ReportAssets& assets,
                              const BuildOptions& options = {});

// `path` relative to `base_dir` as a URL (segments percent-encoded).
std::string relative_url(const std::string& path, const std::string& base_dir);

// build_report_html, written through a temporary file (report_dir is set
// from `path`).
void write_report(const ReportInput& in, const ReportAssets& assets, const std::string& path,
                  const BuildOptions& options = {});

// The Content-Security-Policy of the report: nothing but inline code and
// data:/file: images, so any other request is blocked and shows as an error.
extern const char* const kContentSecurityPolicy;

}  // namespace tensegrity::reports
