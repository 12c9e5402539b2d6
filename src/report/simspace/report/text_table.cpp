#include "simspace/report/text_table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <string_view>

#include "simspace/core/error.hpp"
#include "simspace/core/input_file.hpp"

namespace simspace::report {
namespace {

/// The cells of one line, quotes removed.
std::vector<std::string> split_cells(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else if (c != '\r') {
      cells.back() += c;
    }
  }
  return cells;
}

/// `cell` as a number, NaN when it is empty or not a number.
double number_of(const std::string& cell, bool& is_text) {
  double value = std::numeric_limits<double>::quiet_NaN();
  if (cell.empty()) return value;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec != std::errc() || end != cell.data() + cell.size()) {
    is_text = true;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return value;
}

/// A header cell "name [unit]" as a column without cells.
TextColumn header_column(const std::string& cell) {
  TextColumn c;
  const std::size_t open = cell.find(" [");
  if (open != std::string::npos && cell.back() == ']') {
    c.name = cell.substr(0, open);
    c.unit = cell.substr(open + 2, cell.size() - open - 3);
  } else {
    c.name = cell;
  }
  return c;
}

}  // namespace

const TextColumn* TextTable::find(const std::string& name) const {
  for (const TextColumn& c : columns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

TextTable read_text_table(const std::filesystem::path& file) {
  const std::string text = read_input_file(file, SourceLocation{file.string(), 0, ""});
  TextTable table;
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_cells(line);
    if (table.columns.empty()) {
      for (const std::string& cell : cells) table.columns.push_back(header_column(cell));
      continue;
    }
    if (cells.size() != table.columns.size()) {
      throw InputError(
          SourceLocation{file.string(), line_no, ""},
          fmt::format("{} cells, the header has {}", cells.size(), table.columns.size()));
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
      TextColumn& c = table.columns[k];
      bool is_text = false;
      c.numbers.push_back(number_of(cells[k], is_text));
      c.texts.push_back(cells[k]);
      if (is_text) c.numeric = false;
    }
    ++table.rows;
  }
  return table;
}

std::optional<TextTable> read_text_table_if_present(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return std::nullopt;
  return read_text_table(file);
}

}  // namespace simspace::report
