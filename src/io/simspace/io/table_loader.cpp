#include "simspace/io/table_loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "simspace/core/input_file.hpp"
#include "simspace/core/text.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/loader_support.hpp"

namespace simspace::io {
namespace {

/// The unit string a table axis carries for values of dimension `dim` (SI; "" for a number).
std::string axis_unit(const Dimension& dim) {
  return dim == Dim::dimensionless ? std::string() : si_unit(dim);
}

/// A list whose entries are plain numbers in the unit written at `unit_node`, or (no unit
/// node) quantities each with its own unit.
Column read_list(const ConfigNode& list, const ConfigNode* unit_node, const Dimension& dim) {
  if (!list.is_sequence()) {
    fail_at(list,
            "expected a list of " + describe(dim) + " ([1 s, 2 s] or {values: [1, 2], unit: s})");
  }
  Unit unit{1.0, dim};
  if (unit_node != nullptr) {
    unit = parse_unit(unit_node->as_string(), unit_node->where());
    if (!(unit.dim == dim)) {
      fail_at(*unit_node, "expected a unit of " + describe(dim) + ", got '" +
                              unit_node->as_string() + "' (" + describe(unit.dim) + ")");
    }
  }
  Column out;
  for (const ConfigNode& item : list.items()) {
    if (!item.is_scalar()) {
      fail_at(item, "expected " + describe(dim) + ", got a list or map");
    }
    if (unit_node != nullptr) {
      const std::string written = item.as_string() + " " + unit_node->as_string();
      out.values_si.push_back(in_unit_si(item.as_double(), unit, written, item.where()));
      out.units.push_back(unit_node->as_string());
    } else {
      out.values_si.push_back(item.quantity(dim));
      out.units.push_back(unit_text(item.as_string(), item.where()));
    }
    out.where.push_back(item.where());
  }
  if (out.values_si.empty()) {
    fail_at(list, "the list is empty");
  }
  return out;
}

/// The dimension of a coefficient table axis over `variable`.
Dimension axis_dimension(vehicle::FlightVariable variable) {
  switch (variable) {
    case vehicle::FlightVariable::mach:
      return Dim::dimensionless;
    case vehicle::FlightVariable::altitude:
      return Dim::length;
    default:
      return Dim::angle;
  }
}

/// Flattens nested value lists (last axis fastest) of the given shape into `out`.
void flatten(const ConfigNode& node, std::span<const std::size_t> shape,
             const ConfigNode* unit_node, const Dimension& dim, std::vector<double>& out) {
  if (!node.is_sequence() || node.size() != shape.front()) {
    fail_at(node, fmt::format("expected a list of {} {}", shape.front(),
                              shape.size() > 1 ? "lists (one per breakpoint of the first axis)"
                                               : "values (one per breakpoint)"));
  }
  if (shape.size() == 1) {
    const Column c = read_list(node, unit_node, dim);
    out.insert(out.end(), c.values_si.begin(), c.values_si.end());
    return;
  }
  for (const ConfigNode& item : node.items()) {
    flatten(item, shape.subspan(1), unit_node, dim, out);
  }
}

template <std::size_t N>
vehicle::Coefficient make_coefficient(const ConfigNode& table, std::array<interp::Axis, N> axes,
                                      const Dimension& dim, const std::string& name) {
  std::array<std::size_t, N> shape{};
  for (std::size_t k = 0; k < N; ++k) {
    shape[k] = axes[k].breakpoints.size();
  }
  std::vector<double> data;
  const ConfigNode* unit_node = table.find("unit");
  flatten(table.at("values", "nested lists of values, the last axis fastest"), shape, unit_node,
          dim, data);
  const interp::Method method = read_method(table, "method", interp::Method::linear);
  return located(table, [&] {
    return vehicle::Coefficient(
        interp::Table<N>(name, std::move(axes), std::move(data), method, axis_unit(dim)));
  });
}

/// Runs `read` (which reads the CSV file named at `file`) and adds to an error located in
/// that CSV file the key that named it: "... (the table file of vehicle.yaml:12: ...file)".
template <typename F>
auto with_origin(const ConfigNode& file, F&& read) -> decltype(read()) {
  try {
    return std::forward<F>(read)();
  } catch (const InputError& e) {
    if (e.where().file == file.where().file) throw;
    throw InputError(e.where(),
                     e.message() + " (the table file of " + to_string(file.where()) + ")");
  }
}

/// Throws InputError at the `file:` key when the CSV table has a column that none of `specs`
/// reads (it would be ignored without a word).
void reject_unread_columns(const CsvTable& csv, std::span<const ColumnSpec> specs,
                           const ConfigNode& file) {
  for (const CsvColumn& column : csv.columns()) {
    const auto read = [&](const ColumnSpec& spec) { return spec.name == column.name; };
    if (std::none_of(specs.begin(), specs.end(), read)) {
      std::vector<std::string_view> names;
      for (const ColumnSpec& spec : specs) names.push_back(spec.name);
      fail_at(file, fmt::format("the table file {} has a column {} that this table does not "
                                "read (its columns: {}); remove it or fix its name",
                                quoted_value(csv.file(), k_max_echoed_path_chars),
                                quoted_value(column.name), fmt::join(names, ", ")));
    }
  }
}

/// The columns `specs` of the CSV text `csv` (from the `file:` node `file`).
std::vector<Column> csv_columns(const CsvTable& csv, const ConfigNode& file,
                                std::span<const ColumnSpec> specs) {
  std::vector<Column> out;
  for (const ColumnSpec& spec : specs) {
    const std::span<const double> values = csv.values(spec.name, spec.dim);
    Column c;
    c.values_si.assign(values.begin(), values.end());
    for (std::size_t row = 0; row < values.size(); ++row) {
      c.where.push_back(SourceLocation{csv.file(), csv.line(row), std::string(spec.name)});
      c.units.push_back(csv.column(spec.name).unit);
    }
    if (c.values_si.empty()) {
      fail_at(file, "the table has no rows");
    }
    if (spec.range != nullptr) require_in_range(c, *spec.range);
    out.push_back(std::move(c));
  }
  reject_unread_columns(csv, specs, file);
  return out;
}

/// The identity of a CSV read: the file's path and text, and the columns asked for (names,
/// dimensions, accepted ranges).
std::string csv_read_key(const std::string& path, const std::string& text,
                         std::span<const ColumnSpec> specs) {
  std::string key = fmt::format("{}|{}|{}", path, text.size(), std::hash<std::string>{}(text));
  for (const ColumnSpec& s : specs) {
    key += fmt::format("|{}:{},{},{},{},{}:{}", s.name, s.dim.length, s.dim.mass, s.dim.time,
                       s.dim.temperature, s.dim.angle, static_cast<const void*>(s.range));
  }
  return key;
}

/// Columns parsed from CSV files, kept for the process: an optimiser rebuilding its mission
/// for every design point (a vehicle key) reads the same tables each time, and parsing them
/// (units, ranges, locations) costs far more than reading the text. Keyed on the text itself,
/// so a file changed on disk is parsed again. Thread-safe; reads that fail are not kept.
class CsvColumnsCache {
 public:
  std::optional<std::vector<Column>> find(const std::string& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    return it->second;
  }
  void insert(std::string key, const std::vector<Column>& columns) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() >= k_max_entries) entries_.clear();
    entries_.emplace(std::move(key), columns);
  }

 private:
  static constexpr std::size_t k_max_entries = 256;
  std::mutex mutex_;
  std::unordered_map<std::string, std::vector<Column>> entries_;
};

CsvColumnsCache& csv_columns_cache() {
  static CsvColumnsCache cache;
  return cache;
}

/// The columns `specs` of the CSV file named at `file` (a table's `file:` key).
std::vector<Column> read_csv_columns(const ConfigNode& file, std::span<const ColumnSpec> specs) {
  const std::filesystem::path path = file.as_path();
  const std::string text = read_input_file(path, file.where());
  std::string key = csv_read_key(path.string(), text, specs);
  if (std::optional<std::vector<Column>> kept = csv_columns_cache().find(key)) {
    return std::move(*kept);
  }
  std::vector<Column> out = csv_columns(parse_csv(text, path.string()), file, specs);
  csv_columns_cache().insert(std::move(key), out);
  return out;
}

}  // namespace

Column read_quantity_list(const ConfigNode& node, const Dimension& dim) {
  if (node.is_map()) {
    return read_list(node.at("values", "a list of plain numbers"),
                     &node.at("unit", "the unit of the values"), dim);
  }
  return read_list(node, nullptr, dim);
}

void require_strictly_increasing(const Column& column, std::string_view what) {
  for (std::size_t i = 1; i < column.values_si.size(); ++i) {
    if (!(column.values_si[i] > column.values_si[i - 1])) {
      throw InputError(column.where[i],
                       fmt::format("{} must be strictly increasing: entry {} ({} in SI) is not "
                                   "larger than entry {} ({})",
                                   what, i + 1, column.values_si[i], i, column.values_si[i - 1]));
    }
  }
}

void require_in_range(const Column& column, const Range& range) {
  for (std::size_t i = 0; i < column.values_si.size(); ++i) {
    if (range.contains(column.values_si[i])) {
      continue;
    }
    const std::string& unit = column.units[i];
    const double factor = unit.empty() ? 1.0 : parse_unit(unit).factor_to_si;
    const std::string written =
        fmt::format("{:g}{}{}", column.values_si[i] / factor, unit.empty() ? "" : " ", unit);
    throw InputError(column.where[i], fmt::format("expected {} {}, got '{}' (entry {})", range.what,
                                                  range_text(range, unit), written, i + 1));
  }
}

std::vector<Column> read_columns(const ConfigNode& node, std::span<const ColumnSpec> specs) {
  if (!node.is_map()) {
    fail_at(node, "expected a table: a map of columns, or {file: table.csv}");
  }
  if (const ConfigNode* file = node.find("file")) {
    return with_origin(*file, [&] { return read_csv_columns(*file, specs); });
  }
  std::vector<Column> out;
  for (const ColumnSpec& spec : specs) {
    const ConfigNode& column =
        node.at(spec.name, "a list of " + describe(spec.dim) + ", or a file: key");
    out.push_back(read_quantity_list(column, spec.dim));
    if (out.back().values_si.size() != out.front().values_si.size()) {
      fail_at(column, fmt::format("'{}' has {} entries but '{}' has {}", spec.name,
                                  out.back().values_si.size(), specs.front().name,
                                  out.front().values_si.size()));
    }
    if (spec.range != nullptr) require_in_range(out.back(), *spec.range);
  }
  return out;
}

interp::Method read_method(const ConfigNode& parent, std::string_view key,
                           interp::Method fallback) {
  const ConfigNode* node = parent.find(key);
  if (node == nullptr) {
    return fallback;
  }
  return located(*node, [&] { return interp::method_from_name(node->as_string(), key); });
}

interp::Extrapolation read_extrapolation(const ConfigNode& parent, std::string_view key,
                                         interp::Extrapolation fallback) {
  const ConfigNode* node = parent.find(key);
  if (node == nullptr) {
    return fallback;
  }
  return located(*node, [&] { return interp::extrapolation_from_name(node->as_string(), key); });
}

interp::Table1D read_table1d(const ConfigNode& node, const ColumnSpec& x, const ColumnSpec& y,
                             std::string name, interp::Extrapolation fallback) {
  const std::array<ColumnSpec, 2> specs{x, y};
  std::vector<Column> columns = read_columns(node, specs);
  require_strictly_increasing(columns[0], x.name);
  const interp::Method method = read_method(node, "method", interp::Method::linear);
  interp::Axis axis{std::string(x.name), axis_unit(x.dim), std::move(columns[0].values_si),
                    read_extrapolation(node, "extrapolation", fallback)};
  return located(node, [&] {
    return interp::Table1D(std::move(name), {std::move(axis)}, std::move(columns[1].values_si),
                           method, axis_unit(y.dim));
  });
}

vehicle::Coefficient read_coefficient(const ConfigNode& node, const Dimension& dim,
                                      std::string name) {
  if (node.is_scalar()) {
    return vehicle::Coefficient(node.quantity(dim));
  }
  if (!node.is_map()) {
    fail_at(node, "expected a number or {table: {axes: [...], values: [...]}}");
  }
  const ConfigNode& table = node.at("table", "the coefficient table {axes, values}");
  const ConfigNode& axes_node = table.at("axes", "a list of one or two axes");
  if (!axes_node.is_sequence() || axes_node.size() < 1 || axes_node.size() > 2) {
    fail_at(axes_node, "expected a list of one or two axes {variable, breakpoints}");
  }
  const interp::Extrapolation table_policy =
      read_extrapolation(table, "extrapolation", interp::Extrapolation::error);
  std::vector<interp::Axis> axes;
  for (const ConfigNode& a : axes_node.items()) {
    const ConfigNode& variable_node = a.at("variable", "the flight variable of the axis");
    const std::string variable = variable_node.as_string();
    const vehicle::FlightVariable var = located(
        variable_node, [&] { return vehicle::flight_variable_from_name(variable, "variable"); });
    const Dimension axis_dim = axis_dimension(var);
    const Column breakpoints =
        read_list(a.at("breakpoints", "a list of breakpoints"), a.find("unit"), axis_dim);
    require_strictly_increasing(breakpoints, "breakpoints");
    axes.push_back(interp::Axis{variable, axis_unit(axis_dim), breakpoints.values_si,
                                read_extrapolation(a, "extrapolation", table_policy)});
  }
  if (axes.size() == 1) {
    return make_coefficient<1>(table, {std::move(axes[0])}, dim, name);
  }
  return make_coefficient<2>(table, {std::move(axes[0]), std::move(axes[1])}, dim, name);
}

}  // namespace simspace::io
