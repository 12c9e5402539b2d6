#pragma once
/// What report.html inlines: the front-end libraries from npm (uPlot, d3-array, d3-geo,
/// topojson-client, pinned in report/package-lock.json), the world's land at 1:110m
/// (world-atlas), and the page's own script and style (report/page.js, report/page.css).
/// Embedded at build time (cmake/embed_report_assets.cmake): the page needs no network.

#include <string_view>

namespace simspace::report {

struct ReportAssets {
  std::string_view uplot_css;      ///< uPlot's style sheet
  std::string_view page_css;       ///< the page's style sheet
  std::string_view d3_array_js;    ///< d3-array (which d3-geo needs), minified UMD
  std::string_view d3_geo_js;      ///< d3-geo, minified UMD
  std::string_view topojson_js;    ///< topojson-client, minified UMD
  std::string_view uplot_js;       ///< uPlot, minified IIFE
  std::string_view page_js;        ///< the page: plots, map and tables from the embedded data
  std::string_view land_topojson;  ///< world-atlas land-110m.json (TopoJSON)
};

/// The assets, built into the program.
const ReportAssets& report_assets();

}  // namespace simspace::report
