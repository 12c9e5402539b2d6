#include "simspace/report/html_report.hpp"

#include <fstream>
#include <string_view>

#include "simspace/core/error.hpp"
#include "simspace/core/text.hpp"
#include "simspace/report/report_assets.hpp"
#include "simspace/report/run_folder.hpp"

namespace fs = std::filesystem;

namespace simspace::report {
namespace {

/// `json` as the text of a <script type="application/json">: "</" written "<\/" (the same
/// JSON) so that no string in it can close the element.
std::string script_json(const nlohmann::json& json) {
  std::string text = json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + 64);
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

void append_script(std::string& html, std::string_view code) {
  html += "<script>";
  html += code;
  html += "</script>\n";
}

}  // namespace

std::string report_html(const nlohmann::json& data) {
  const ReportAssets& a = report_assets();
  const nlohmann::json& summary = data.value("summary", nlohmann::json::object());
  const std::string title = summary.contains("mission") && summary["mission"].is_string()
                                ? summary["mission"].get<std::string>()
                                : data.value("folder", std::string("simspace"));
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>simspace report: " + xml_escaped(title) + "</title>\n<style>";
  html += a.uplot_css;
  html += a.page_css;
  html += "</style>\n</head>\n<body>\n<main id=\"report\"></main>\n";
  html +=
      "<script type=\"application/json\" id=\"simspace-data\">" + script_json(data) + "</script>\n";
  html += "<script type=\"application/json\" id=\"simspace-land\">";
  html += a.land_topojson;
  html += "</script>\n";
  for (std::string_view code : {a.d3_array_js, a.d3_geo_js, a.topojson_js, a.uplot_js, a.page_js}) {
    append_script(html, code);
  }
  html += "</body>\n</html>\n";
  return html;
}

fs::path write_report(const fs::path& dir) {
  const std::string html = report_html(read_run_folder(dir));
  const fs::path file = dir / "report.html";
  const fs::path partial = dir / "report.html.partial";
  {
    std::ofstream out(partial, std::ios::binary);
    out << html;
    if (!out) {
      std::error_code ec;
      fs::remove(partial, ec);
      throw InputError(SourceLocation{"<command line>", 0, "OUT_DIR"},
                       "cannot write " + file.string());
    }
  }
  fs::rename(partial, file);
  return file;
}

}  // namespace simspace::report
