#pragma once
/// The CSV files a run writes (trajectory.csv, impacts.csv, history.csv), read back by the
/// report: a header of "name [unit]" cells, then rows whose cells are numbers, empty (a value
/// not defined there: NaN) or text (the phase and part names).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace simspace::report {

/// One column: its name and unit as the header writes them, and its cells.
struct TextColumn {
  std::string name;
  std::string unit;                ///< "" when the header gives none
  std::vector<double> numbers;     ///< each cell as a number; NaN for an empty or text cell
  std::vector<std::string> texts;  ///< each cell's text (for the text columns)
  bool numeric = true;             ///< false when some cell is text that is not a number
};

/// A table of columns, all of the same length.
struct TextTable {
  std::vector<TextColumn> columns;
  std::size_t rows = 0;

  /// The column called `name`, or null.
  const TextColumn* find(const std::string& name) const;
};

/// Reads `file` (InputError naming it when it cannot be read or a row has a cell count that
/// differs from the header's). Cells may be quoted with '"' (a doubled '"' inside).
TextTable read_text_table(const std::filesystem::path& file);

/// As read_text_table, or nullopt when `file` does not exist.
std::optional<TextTable> read_text_table_if_present(const std::filesystem::path& file);

}  // namespace simspace::report
