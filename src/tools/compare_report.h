// The page of `pathlab compare`: DIR/index.html, one self-contained file (inline CSS and JS, no
// network, opens from the file system) that shows the images and numbers of a CompareResult.
// The C++ side only writes the data, as one JSON object inside the page; the layout, the exposure
// slider and the flip viewer are the template's (compare_report_template.cpp), so the HTML lives
// in one place.
#pragma once

#include <string>

#include "tools/compare_command.h"

namespace pathlab {

// The JSON object the page is built from (also what tests read back). Numbers are printed with
// 9 significant digits.
std::string compareReportJson(const CompareResult& result, const CompareOptions& options);

// The template with @TITLE@ and @DATA_JSON@ filled in.
std::string compareReportHtml(const CompareResult& result, const CompareOptions& options);

// The page's table as Markdown (DIR/summary.md): one row per integrator with spp, render time,
// throughput, peak memory and, with a reference, RMSE, relMSE, mean ratio and the RMSE-vs-time
// slope, for pasting into notes and papers.
std::string compareSummaryMarkdown(const CompareResult& result, const CompareOptions& options);

// The page template (compare_report_template.cpp).
const char* compareReportTemplate();

}  // namespace pathlab
