#include "simspace/campaign/sample_record.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace simspace::campaign {
namespace {

constexpr std::string_view k_status_names[] = {"ok", "limit_violated", "incomplete", "failed"};

void append_number(std::string& line, double v) {
  // fmt's default for a double is the shortest text that reads back exactly; non-finite
  // values are written nan (what strtod reads back).
  line += std::isfinite(v) ? fmt::format(",{}", v) : std::string(",nan");
}

/// Reads the next comma-separated field of `rest` as a double (strtod's grammar: "nan" too).
bool read_number(std::string_view& rest, double& out) {
  const std::size_t comma = rest.find(',');
  if (comma == std::string_view::npos) return false;
  const std::string field(rest.substr(0, comma));
  rest.remove_prefix(comma + 1);
  if (field.empty()) return false;
  char* end = nullptr;
  out = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size();
}

}  // namespace

std::string to_string(SampleStatus status) {
  return std::string(k_status_names[static_cast<std::size_t>(status)]);
}

std::optional<SampleStatus> status_from_string(std::string_view text) {
  for (std::size_t i = 0; i < std::size(k_status_names); ++i) {
    if (text == k_status_names[i]) return static_cast<SampleStatus>(i);
  }
  return std::nullopt;
}

std::string csv_header(const Campaign& campaign) {
  std::string line = "sample";
  for (const Dispersion& d : campaign.dispersions) {
    line += fmt::format(",{} [{}]", d.name, d.unit.text);
  }
  for (const Output& o : campaign.outputs) line += fmt::format(",{} [{}]", o.name, o.unit.text);
  return line + ",status,message\n";
}

std::string csv_line(const SampleRecord& record) {
  std::string line = fmt::format("{}", record.index);
  for (double v : record.inputs) append_number(line, v);
  for (double v : record.outputs) append_number(line, v);
  std::string message = record.message;
  for (char& c : message) {
    if (c == '"') c = '\'';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return line + fmt::format(",{},\"{}\"\n", to_string(record.status), message);
}

std::optional<SampleRecord> parse_csv_line(std::string_view line, std::size_t inputs,
                                           std::size_t outputs) {
  SampleRecord r;
  const std::size_t comma = line.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  const auto [end, ec] = std::from_chars(line.data(), line.data() + comma, r.index);
  if (ec != std::errc() || end != line.data() + comma) return std::nullopt;
  std::string_view rest = line.substr(comma + 1);
  r.inputs.resize(inputs);
  r.outputs.resize(outputs);
  for (double& v : r.inputs) {
    if (!read_number(rest, v)) return std::nullopt;
  }
  for (double& v : r.outputs) {
    if (!read_number(rest, v)) return std::nullopt;
  }
  const std::size_t status_end = rest.find(',');
  if (status_end == std::string_view::npos) return std::nullopt;
  const std::optional<SampleStatus> status = status_from_string(rest.substr(0, status_end));
  std::string_view message = rest.substr(status_end + 1);
  if (!status || message.size() < 2 || message.front() != '"' || message.back() != '"') {
    return std::nullopt;
  }
  r.status = *status;
  r.message = std::string(message.substr(1, message.size() - 2));
  return r;
}

}  // namespace simspace::campaign
