#include "simspace/io/config_loader.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "simspace/core/input_file.hpp"
#include "simspace/core/text.hpp"
#include "simspace/io/yaml_tree.hpp"

namespace simspace::io {

namespace fs = std::filesystem;

namespace {

/// A value the user wrote, quoted, cut to its first characters and with control bytes
/// escaped (core/text.hpp).
std::string in_quotes(std::string_view text) {
  return quoted_value(text);
}

// ---- Includes -------------------------------------------------------------------------------

/// The chain of files being included, outermost first, to detect cycles, and the node budget
/// that the files of one load share.
struct IncludeChain {
  std::vector<fs::path> canonical;
  std::vector<std::string> shown;
  NodeBudget budget;

  std::string describe(const std::string& closing) const {
    std::string out;
    for (const std::string& s : shown) {
      out += s + " -> ";
    }
    return out + closing;
  }
};

std::vector<const ConfigNode*> include_names(const ConfigNode& include) {
  if (include.is_scalar()) {
    return {&include};
  }
  if (!include.is_sequence() && !include.is_null()) {
    throw InputError(include.where(), "expected a file name or a list of file names");
  }
  std::vector<const ConfigNode*> out;
  for (const ConfigNode& item : include.items()) {
    if (!item.is_scalar()) {
      throw InputError(item.where(), "expected a file name, got a " +
                                         std::string(item.is_map() ? "map" : "sequence or null"));
    }
    out.push_back(&item);
  }
  return out;
}

ConfigNode load_tree(std::string_view text, const fs::path& file, IncludeChain& chain);

/// The path that identifies `file` in the include chain: its weakly canonical form, or its
/// normal absolute form when that cannot be resolved (a name too long, a loop of links); the
/// read that follows then reports the cause at the naming key.
fs::path identity_of(const fs::path& file) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(file, ec);
  if (!ec) return canonical;
  const fs::path absolute = fs::absolute(file, ec);
  return ec ? file.lexically_normal() : absolute.lexically_normal();
}

ConfigNode load_included(const ConfigNode& name, const fs::path& including, IncludeChain& chain) {
  const fs::path file = (including.parent_path() / name.as_string()).lexically_normal();
  const fs::path canonical = identity_of(file);
  if (std::find(chain.canonical.begin(), chain.canonical.end(), canonical) !=
      chain.canonical.end()) {
    throw InputError(name.where(), "include cycle: " + chain.describe(file.string()));
  }
  if (chain.canonical.size() >= k_max_include_depth) {
    throw InputError(name.where(),
                     "includes nested more than " + std::to_string(k_max_include_depth) +
                         " files deep (k_max_include_depth): " + chain.describe(file.string()));
  }
  const std::string text = read_input_file(file, name.where());
  chain.canonical.push_back(canonical);
  chain.shown.push_back(file.string());
  ConfigNode tree = load_tree(text, file, chain);
  chain.canonical.pop_back();
  chain.shown.pop_back();
  return tree;
}

ConfigNode load_tree(std::string_view text, const fs::path& file, IncludeChain& chain) {
  ConfigNode root = parse_yaml_tree(text, file.string(), true, "", chain.budget);
  if (root.is_null()) {
    root = ConfigNode::make_map(SourceLocation{file.string(), 0, ""});
  }
  if (!root.is_map()) {
    throw InputError(root.where(), "expected a map of keys at the top level");
  }
  ConfigNode merged = ConfigNode::make_map(root.where());
  if (const ConfigNode* include = root.find_mutable("include")) {
    for (const ConfigNode* name : include_names(*include)) {
      merged.merge(load_included(*name, file, chain));
    }
    root.erase("include");
  }
  // `set:` entries of this file are applied after its own keys, as `--set` would be.
  std::optional<ConfigNode> assignments;
  if (const ConfigNode* set = root.find("set")) {
    if (!set->is_map()) {
      throw InputError(set->where(),
                       "expected a map of key paths to values, e.g. set: {launch.azimuth: 95 deg}");
    }
    assignments = *set;
    root.erase("set");
  }
  merged.merge(std::move(root));
  if (assignments) {
    for (const ConfigNode& entry : assignments->entries()) {
      node_at_path(merged, entry.name(), entry.where()).merge(entry);
    }
  }
  return merged;
}

// ---- Overrides ------------------------------------------------------------------------------

/// One step of an override path: a map key, a sequence index, or the element of a sequence
/// of maps whose `name` is `element_name` (`phases[stage2_burn]`).
struct PathStep {
  std::string key;
  std::optional<std::size_t> index;
  std::string element_name;
};

/// Whether `text` may name an element between brackets: letters, digits, '_' and '-', not
/// starting with a digit or '-' (a malformed index).
bool is_element_name(std::string_view text) {
  if (text.empty() || (text[0] >= '0' && text[0] <= '9') || text[0] == '-') return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

std::vector<PathStep> parse_path(std::string_view path, const SourceLocation& where) {
  const auto malformed = [&](const std::string& why) {
    return InputError(where, "malformed key path " + in_quotes(path) + ": " + why +
                                 " (expected keys separated by '.', with optional [index])");
  };
  std::vector<PathStep> steps;
  std::size_t pos = 0;
  while (true) {
    const std::size_t end = std::min(path.find_first_of(".[]", pos), path.size());
    if (end == pos) {
      throw malformed(pos == 0 && !path.empty() && path[0] == '['
                          ? "the top level is a map, so a path starts with a key"
                          : "empty key at position " + std::to_string(pos + 1));
    }
    steps.push_back({std::string(path.substr(pos, end - pos)), std::nullopt, ""});
    pos = end;
    while (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      std::size_t index = 0;
      const char* first = path.data() + pos + 1;
      const char* last = path.data() + (close == std::string_view::npos ? path.size() : close);
      const auto [ptr, ec] = std::from_chars(first, last, index);
      if (close != std::string_view::npos && is_element_name(std::string_view(first, last))) {
        steps.push_back({"", std::nullopt, std::string(first, last)});
        pos = close + 1;
        continue;
      }
      if (close == std::string_view::npos || ec != std::errc{} || ptr != last) {
        throw malformed("expected a non-negative integer index or an element's name between "
                        "'[' and ']'");
      }
      steps.push_back({"", index, ""});
      pos = close + 1;
    }
    if (pos == path.size()) {
      return steps;
    }
    if (path[pos] != '.') {
      throw malformed("unexpected " + in_quotes(path.substr(pos, 1)) + " at position " +
                      std::to_string(pos + 1));
    }
    ++pos;
  }
}

/// The index of the element of sequence `node` whose `name` is `name`; InputError naming the
/// names there are when none is.
std::size_t element_named(ConfigNode& node, const std::string& name, const SourceLocation& here) {
  if (!node.is_sequence()) {
    throw InputError(here, "cannot look up '" + name + "' in a value that is not a sequence");
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const ConfigNode* e = node.element_mutable(i);
    const ConfigNode* n = e != nullptr && e->is_map() ? e->find("name") : nullptr;
    if (n == nullptr || !n->is_scalar()) continue;
    if (n->as_string() == name) return i;
    names.push_back(n->as_string());
  }
  throw InputError(here, fmt::format("no element named '{}' (the names are: {})", name,
                                     names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
}

/// Walks one step down from `node` for an override, creating a missing map key as a null.
ConfigNode* step_into(ConfigNode& node, const PathStep& step, const SourceLocation& here) {
  if (!step.element_name.empty()) {
    return node.element_mutable(element_named(node, step.element_name, here));
  }
  if (step.index) {
    if (!node.is_sequence()) {
      throw InputError(here, "cannot index into a value that is not a sequence");
    }
    ConfigNode* element = node.element_mutable(*step.index);
    if (element == nullptr) {
      throw InputError(here, "index " + std::to_string(*step.index) +
                                 " out of range (the sequence has " + std::to_string(node.size()) +
                                 " elements)");
    }
    return element;
  }
  if (!node.is_map() && !node.is_null()) {
    throw InputError(here,
                     "cannot set key " + in_quotes(step.key) + " inside a value that is not a map");
  }
  ConfigNode* child = node.find_mutable(step.key);
  return child != nullptr ? child : &node.set(step.key, ConfigNode::make_null(here));
}

// ---- CSV ------------------------------------------------------------------------------------

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = line.find(',', pos);
    cells.push_back(
        trim(line.substr(pos, comma == std::string_view::npos ? line.npos : comma - pos)));
    if (comma == std::string_view::npos) {
      return cells;
    }
    pos = comma + 1;
  }
}

/// One header cell "name [unit]"; `factor_to_si` receives the SI value of one unit.
CsvColumn parse_header_cell(std::string_view cell, const SourceLocation& where,
                            double& factor_to_si) {
  CsvColumn column;
  const std::size_t open = cell.find('[');
  column.name = std::string(trim(cell.substr(0, open)));
  if (open != std::string_view::npos) {
    if (cell.back() != ']') {
      throw InputError(where, "expected 'name [unit]' in the header, got " + in_quotes(cell));
    }
    column.unit = std::string(trim(cell.substr(open + 1, cell.size() - open - 2)));
  }
  if (column.name.empty()) {
    throw InputError(where, "empty column name in the header");
  }
  factor_to_si = 1.0;
  if (!column.unit.empty()) {
    const Unit unit = parse_unit(column.unit, SourceLocation{where.file, where.line, column.name});
    column.dim = unit.dim;
    factor_to_si = unit.factor_to_si;
  }
  return column;
}

/// Reads the header line into columns, and each column's factor to SI into `factors`.
std::vector<CsvColumn> parse_header(std::string_view line, const SourceLocation& where,
                                    std::vector<double>& factors) {
  std::vector<CsvColumn> columns;
  for (std::string_view cell : split_cells(line)) {
    double factor = 1.0;
    CsvColumn column = parse_header_cell(cell, where, factor);
    for (const CsvColumn& earlier : columns) {
      if (earlier.name == column.name) {
        throw InputError(where, "duplicate column " + in_quotes(column.name));
      }
    }
    factors.push_back(factor);
    columns.push_back(std::move(column));
  }
  return columns;
}

void parse_row(std::string_view line, const SourceLocation& where, std::vector<CsvColumn>& columns,
               const std::vector<double>& factors) {
  const std::vector<std::string_view> cells = split_cells(line);
  if (cells.size() != columns.size()) {
    throw InputError(where, "row has " + std::to_string(cells.size()) + " values, the header has " +
                                std::to_string(columns.size()) + " columns");
  }
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::optional<double> value = parse_number(cells[c]);
    if (!value) {
      throw InputError(SourceLocation{where.file, where.line, columns[c].name},
                       "expected a number, got " + in_quotes(cells[c]));
    }
    const SourceLocation cell{where.file, where.line, columns[c].name};
    const std::string written = fmt::format("{} {}", cells[c], columns[c].unit);
    columns[c].values_si.push_back(
        in_unit_si(*value, Unit{factors[c], columns[c].dim}, written, cell));
  }
}

/// Throws InputError at `where` for a line of a CSV file holding a NUL byte (a binary file,
/// whose rows would otherwise be cut there) or text that is not UTF-8.
void check_csv_text(std::string_view line, const SourceLocation& where) {
  const std::size_t nul = line.find('\0');
  if (nul != std::string_view::npos) {
    throw InputError(where, "a NUL byte at column " + std::to_string(nul + 1) +
                                ": the file is binary data, not CSV text");
  }
  const std::size_t bad = invalid_utf8_offset(line);
  if (bad != std::string_view::npos) {
    throw InputError(where, "text that is not UTF-8 at column " + std::to_string(bad + 1) + " (" +
                                quoted_value(line) + ")");
  }
}

}  // namespace

// ---- Public API -----------------------------------------------------------------------------

ConfigNode parse_config(std::string_view yaml_text, const fs::path& file_name,
                        std::span<const std::string> set_overrides) {
  IncludeChain chain{{identity_of(file_name)}, {file_name.string()}, NodeBudget{}};
  ConfigNode root = load_tree(yaml_text, file_name, chain);
  for (const std::string& assignment : set_overrides) {
    apply_override(root, assignment);
  }
  return root;
}

ConfigNode load_config(const fs::path& file, std::span<const std::string> set_overrides,
                       const SourceLocation& named_at) {
  const std::string text = read_input_file(
      file, named_at.file.empty() ? SourceLocation{file.string(), 0, ""} : named_at);
  return parse_config(text, file, set_overrides);
}

ConfigNode& node_at_path(ConfigNode& root, std::string_view path, const SourceLocation& where) {
  const std::vector<PathStep> steps =
      parse_path(path, SourceLocation{where.file, where.line, std::string(path)});
  ConfigNode* node = &root;
  std::string key;
  for (const PathStep& step : steps) {
    if (!step.element_name.empty()) {
      key += fmt::format("[{}]", step.element_name);
    } else if (step.index) {
      key += fmt::format("[{}]", *step.index);
    } else {
      if (!key.empty()) key.push_back('.');
      key.append(step.key);
    }
    node = step_into(*node, step, SourceLocation{where.file, where.line, key});
  }
  return *node;
}

std::string canonical_path(ConfigNode& root, std::string_view path, const SourceLocation& where) {
  const std::vector<PathStep> steps =
      parse_path(path, SourceLocation{where.file, where.line, std::string(path)});
  const SourceLocation here{where.file, where.line, std::string(path)};
  ConfigNode* node = &root;  // null once the path leaves what the tree has
  std::string key;
  for (const PathStep& step : steps) {
    if (step.key.empty()) {
      const bool look_up = node != nullptr && !step.element_name.empty();
      const std::size_t i = look_up ? element_named(*node, step.element_name, here)
                                    : step.index.value_or(0);
      key += look_up || step.index ? fmt::format("[{}]", i)
                                   : fmt::format("[{}]", step.element_name);
      node = node != nullptr && node->is_sequence() ? node->element_mutable(i) : nullptr;
    } else {
      if (!key.empty()) key.push_back('.');
      key.append(step.key);
      node = node != nullptr && node->is_map() ? node->find_mutable(step.key) : nullptr;
    }
  }
  return key;
}

void apply_override(ConfigNode& root, std::string_view assignment) {
  const std::string file(k_command_line);
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) {
    throw InputError(SourceLocation{file, 0, std::string(trim(assignment))},
                     "expected key.path=value, got " + in_quotes(assignment));
  }
  const std::string path(trim(assignment.substr(0, eq)));
  const std::size_t bad = invalid_utf8_offset(assignment);
  if (bad != std::string_view::npos) {
    throw InputError(SourceLocation{file, 0, printable(path)},
                     "an override that is not UTF-8 (byte " + std::to_string(bad + 1) + " of " +
                         in_quotes(assignment) + "): text must be UTF-8");
  }
  ConfigNode& node = node_at_path(root, path, SourceLocation{file, 0, path});
  NodeBudget budget;
  node.merge(parse_yaml_tree(assignment.substr(eq + 1), file, false, path, budget));
}

CsvTable::CsvTable(std::string file, int header_line, std::vector<CsvColumn> columns,
                   std::vector<int> row_lines)
    : file_(std::move(file)),
      header_line_(header_line),
      columns_(std::move(columns)),
      row_lines_(std::move(row_lines)) {}

bool CsvTable::has(std::string_view name) const noexcept {
  return std::any_of(columns_.begin(), columns_.end(),
                     [&](const CsvColumn& c) { return c.name == name; });
}

const CsvColumn& CsvTable::column(std::string_view name) const {
  std::vector<std::string_view> present;
  for (const CsvColumn& c : columns_) {
    if (c.name == name) {
      return c;
    }
    present.push_back(c.name);
  }
  throw InputError(
      SourceLocation{file_, header_line_, std::string(name)},
      fmt::format("missing column '{}' (columns: {})", name, fmt::join(present, ", ")));
}

std::span<const double> CsvTable::values(std::string_view name, const Dimension& expected) const {
  const CsvColumn& c = column(name);
  const SourceLocation header{file_, header_line_, c.name};
  if (!c.unit.empty() && c.dim != expected) {
    throw InputError(header, "expected " + describe(expected) + ", got unit " + in_quotes(c.unit) +
                                 " (" + describe(c.dim) + ")");
  }
  if (c.unit.empty() && needs_unit(expected)) {
    throw InputError(header, fmt::format("the column '{}' holds {} and needs a unit in the header, "
                                         "e.g. '{} [deg]'",
                                         c.name, describe(expected), c.name));
  }
  // The magnitude bound of the dimension the reader expects (a column without a unit is SI).
  const double factor = c.unit.empty() ? 1.0 : parse_unit(c.unit, header).factor_to_si;
  for (std::size_t row = 0; row < c.values_si.size(); ++row) {
    const double value_si = c.values_si[row];
    checked_si(value_si, expected, fmt::format("{:g} {}", value_si / factor, c.unit),
               SourceLocation{file_, row_lines_[row], c.name});
  }
  return c.values_si;
}

CsvTable parse_csv(std::string_view text, const std::string& file_name) {
  std::vector<CsvColumn> columns;
  std::vector<double> factors;
  std::vector<int> row_lines;
  int header_line = 0;
  int line_no = 0;
  std::size_t pos = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a UTF-8 byte-order mark
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const SourceLocation where{file_name, line_no, ""};
    check_csv_text(raw, where);
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') {
      continue;
    }
    if (header_line == 0) {
      columns = parse_header(line, where, factors);
      header_line = line_no;
    } else {
      parse_row(line, where, columns, factors);
      row_lines.push_back(line_no);
    }
  }
  if (header_line == 0) {
    throw InputError(SourceLocation{file_name, 0, ""},
                     "no header row: expected 'name [unit], ...' as the first line");
  }
  return CsvTable(file_name, header_line, std::move(columns), std::move(row_lines));
}

CsvTable load_csv(const fs::path& file, const SourceLocation& named_at) {
  const SourceLocation asked_from =
      named_at.file.empty() ? SourceLocation{file.string(), 0, ""} : named_at;
  return parse_csv(read_input_file(file, asked_from), file.string());
}

}  // namespace simspace::io
