#include "simspace/report/campaign_folder.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/report/folder_files.hpp"
#include "simspace/report/text_table.hpp"

namespace fs = std::filesystem;

namespace simspace::report {
namespace {

using nlohmann::json;

/// statistics.json, with the parts the page needs checked: InputError naming the file.
json read_statistics(const fs::path& file) {
  json s = read_json_file(file);
  const bool complete = s.is_object() && s.contains("samples") && s["samples"].is_number() &&
                        s.contains("status") && s["status"].is_object() && s.contains("outputs") &&
                        s["outputs"].is_array();
  if (!complete) {
    throw InputError(SourceLocation{file.string(), 0, ""},
                     "not a campaign's statistics: expected an object with samples, status and "
                     "outputs (docs/montecarlo.md)");
  }
  return s;
}

/// The table's rows in the order of their sample index.
std::vector<std::size_t> rows_by_sample(const TextTable& t, const fs::path& file) {
  const TextColumn* sample = t.find("sample");
  if (sample == nullptr || !sample->numeric) {
    throw InputError(SourceLocation{file.string(), 1, "sample"}, "no numeric column 'sample'");
  }
  std::vector<std::size_t> rows(t.rows);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::stable_sort(rows.begin(), rows.end(), [sample](std::size_t a, std::size_t b) {
    return sample->numbers[a] < sample->numbers[b];
  });
  return rows;
}

/// The rows shown (k_max_shown_samples): every stride-th in sample order, and every row whose
/// status is not ok when there are no more of them than the maximum.
std::vector<std::size_t> shown_rows(const std::vector<std::size_t>& ordered,
                                    const TextColumn* status, std::size_t stride) {
  const auto not_ok = [status](std::size_t r) {
    return status != nullptr && status->texts[r] != "ok";
  };
  const auto failures =
      static_cast<std::size_t>(std::count_if(ordered.begin(), ordered.end(), not_ok));
  const bool keep_failures = failures <= k_max_shown_samples;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    if (i % stride == 0 || (keep_failures && not_ok(ordered[i]))) rows.push_back(ordered[i]);
  }
  return rows;
}

/// The numeric column of samples.csv of the output `o` of statistics.json, or null.
const TextColumn* output_column(const TextTable& t, const json& o) {
  if (!o.is_object()) return nullptr;
  const auto name = o.find("name");
  if (name == o.end() || !name->is_string()) return nullptr;
  const TextColumn* c = t.find(name->get<std::string>());
  return c != nullptr && c->numeric ? c : nullptr;
}

/// The shown samples of samples.csv: index, status and the columns of `outputs`.
json samples_json(const TextTable& t, const fs::path& file, const json& outputs) {
  const std::vector<std::size_t> ordered = rows_by_sample(t, file);
  const std::size_t stride =
      std::max<std::size_t>(1, (t.rows + k_max_shown_samples - 1) / k_max_shown_samples);
  const TextColumn* status = t.find("status");
  const std::vector<std::size_t> rows = shown_rows(ordered, status, stride);
  json samples = {{"rows", t.rows},          {"shown", rows.size()},    {"stride", stride},
                  {"sample", json::array()}, {"status", json::array()}, {"columns", json::object()},
                  {"units", json::object()}};
  for (std::size_t r : rows) {
    samples["sample"].push_back(t.find("sample")->numbers[r]);
    samples["status"].push_back(status != nullptr ? status->texts[r] : std::string("ok"));
  }
  for (const json& o : outputs) {
    const TextColumn* c = output_column(t, o);
    if (c == nullptr) continue;
    json values = json::array();
    for (std::size_t r : rows) values.push_back(number_or_null(c->numbers[r]));
    samples["columns"][c->name] = std::move(values);
    samples["units"][c->name] = c->unit;
  }
  return samples;
}

/// A histogram of the finite values of `c` over every row.
json histogram_json(const TextColumn& c) {
  std::vector<double> v;
  std::copy_if(c.numbers.begin(), c.numbers.end(), std::back_inserter(v),
               [](double x) { return std::isfinite(x); });
  if (v.empty()) return {{"lower", nullptr}, {"width", nullptr}, {"counts", json::array()}};
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const bool spread = *hi > *lo;
  const auto rice =
      static_cast<std::size_t>(std::ceil(2.0 * std::cbrt(static_cast<double>(v.size()))));
  const std::size_t bins = spread ? std::clamp<std::size_t>(rice, 5, k_max_histogram_bins) : 1;
  // One value only: one bin centred on it, a thousandth of its magnitude wide.
  const double width =
      spread ? (*hi - *lo) / static_cast<double>(bins) : std::max(std::abs(*lo), 1.0) * 1e-3;
  const double lower = spread ? *lo : *lo - width / 2;
  std::vector<std::size_t> counts(bins, 0);
  for (double x : v) {
    const auto bin = static_cast<std::size_t>(std::max(0.0, std::floor((x - lower) / width)));
    ++counts[std::min(bin, bins - 1)];
  }
  return {{"lower", lower}, {"width", width}, {"counts", counts}};
}

json histograms_json(const TextTable& t, const json& outputs) {
  json histograms = json::object();
  for (const json& o : outputs) {
    if (const TextColumn* c = output_column(t, o)) histograms[c->name] = histogram_json(*c);
  }
  return histograms;
}

}  // namespace

bool is_campaign_folder(const fs::path& dir) {
  return fs::exists(dir / "statistics.json");
}

json read_campaign_folder(const fs::path& dir) {
  json mc = json::object();
  mc["statistics"] = read_statistics(dir / "statistics.json");
  const fs::path summary = dir / "summary.json";
  mc["summary"] = fs::exists(summary) ? read_json_file(summary) : json::object();
  // The seed as text: a JavaScript number holds integers exactly only up to 2^53.
  if (mc["statistics"].contains("seed")) mc["seed"] = mc["statistics"]["seed"].dump();
  const json& outputs = mc["statistics"]["outputs"];
  const fs::path samples = dir / "samples.csv";
  if (const std::optional<TextTable> t = read_text_table_if_present(samples)) {
    mc["samples"] = samples_json(*t, samples, outputs);
    mc["histograms"] = histograms_json(*t, outputs);
  }
  if (fs::exists(dir / "impact_ellipses.geojson")) {
    mc["impact_ellipses"] = read_json_file(dir / "impact_ellipses.geojson");
  }
  return {{"folder", dir.filename().string()}, {"montecarlo", std::move(mc)}};
}

}  // namespace simspace::report
