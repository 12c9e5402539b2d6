#include "simspace/report/run_folder.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/core/input_file.hpp"
#include "simspace/report/campaign_folder.hpp"
#include "simspace/report/folder_files.hpp"
#include "simspace/report/text_table.hpp"

namespace fs = std::filesystem;

namespace simspace::report {
namespace {

/// The trajectory columns a report plots (docs/outputs.md names).
constexpr std::array k_plotted = {"t",
                                  "altitude",
                                  "downrange",
                                  "v_inertial",
                                  "v_relative",
                                  "gamma_inertial",
                                  "gamma_relative",
                                  "qbar",
                                  "axial_load_factor",
                                  "mass",
                                  "alpha",
                                  "alpha_total",
                                  "mach"};

/// The rows plotted: every `stride`-th, the last, and each row that starts a phase.
std::vector<std::size_t> plotted_rows(const TextTable& t) {
  const std::size_t stride = t.rows / k_max_plotted_rows + 1;
  const TextColumn* phase = t.find("phase");
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < t.rows; ++r) {
    const bool starts_phase = phase != nullptr && r > 0 && phase->texts[r] != phase->texts[r - 1];
    if (r % stride == 0 || r + 1 == t.rows || starts_phase) rows.push_back(r);
  }
  return rows;
}

nlohmann::json trajectory_json(const TextTable& t) {
  const std::vector<std::size_t> rows = plotted_rows(t);
  nlohmann::json columns = nlohmann::json::object();
  nlohmann::json units = nlohmann::json::object();
  for (const char* name : k_plotted) {
    const TextColumn* c = t.find(name);
    if (c == nullptr || !c->numeric) continue;
    nlohmann::json values = nlohmann::json::array();
    for (std::size_t r : rows) values.push_back(number_or_null(c->numbers[r]));
    columns[name] = std::move(values);
    units[name] = c->unit;
  }
  return {{"columns", columns}, {"units", units}, {"rows", t.rows}};
}

/// Every column of a table as name -> cells (numbers, or texts for a text column), with units.
nlohmann::json table_json(const TextTable& t) {
  nlohmann::json columns = nlohmann::json::object();
  nlohmann::json units = nlohmann::json::object();
  for (const TextColumn& c : t.columns) {
    nlohmann::json cells = nlohmann::json::array();
    for (std::size_t r = 0; r < t.rows; ++r) {
      cells.push_back(c.numeric ? number_or_null(c.numbers[r]) : nlohmann::json(c.texts[r]));
    }
    columns[c.name] = std::move(cells);
    units[c.name] = c.unit;
  }
  return {{"columns", columns}, {"units", units}, {"order", nlohmann::json::array()}};
}

}  // namespace

nlohmann::json read_json_file(const fs::path& file) {
  const std::string text = read_input_file(file, SourceLocation{file.string(), 0, ""});
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(SourceLocation{file.string(), 0, ""}, std::string("not JSON: ") + e.what());
  }
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nullptr;
}

nlohmann::json read_run_folder(const fs::path& dir) {
  if (is_campaign_folder(dir)) return read_campaign_folder(dir);
  const fs::path trajectory = dir / "trajectory.csv";
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(trajectory) && !fs::exists(summary)) {
    throw InputError(SourceLocation{"<command line>", 0, "OUT_DIR"},
                     dir.string() +
                         " holds no trajectory.csv, summary.json nor statistics.json: the output "
                         "folder of `simspace run`, `simspace optimize` or `simspace montecarlo` "
                         "is expected");
  }
  nlohmann::json data = nlohmann::json::object();
  data["folder"] = dir.filename().string();
  data["summary"] = fs::exists(summary) ? read_json_file(summary) : nlohmann::json::object();
  if (fs::exists(trajectory)) data["trajectory"] = trajectory_json(read_text_table(trajectory));
  if (fs::exists(dir / "ground_track.geojson")) {
    data["ground_track"] = read_json_file(dir / "ground_track.geojson");
  }
  for (const auto& [key, file] :
       {std::pair{"impacts", "impacts.csv"}, std::pair{"history", "history.csv"}}) {
    if (const std::optional<TextTable> t = read_text_table_if_present(dir / file)) {
      nlohmann::json table = table_json(*t);
      for (const TextColumn& c : t->columns) table["order"].push_back(c.name);
      data[key] = std::move(table);
    }
  }
  return data;
}

}  // namespace simspace::report
