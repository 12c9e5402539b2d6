#pragma once
/// Reading mission files (YAML) into a ConfigNode tree, with includes and command-line
/// overrides, and reading CSV tables whose header names each column's unit.
///
/// Later definitions supersede earlier ones, as the paper's input processor allows data "fed in
/// any order and superseded" (§2.6, bucket concept): included files first, in the order listed,
/// then the including file, then each `--set` override in the order given. Maps merge key by key;
/// scalars and sequences are replaced whole. Every node keeps the location (file, line, key path)
/// of its winning definition.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_node.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/io/yaml_tree.hpp"

namespace simspace::io {

/// The most files an include chain nests (a file, a file it includes, ...).
inline constexpr std::size_t k_max_include_depth = 16;

/// File name given to values that come from `--set` overrides.
inline constexpr std::string_view k_command_line = "<command line>";

/// Loads the YAML mission file `file` and returns its tree with includes merged and the
/// `set_overrides` ("key.path=value") applied in order.
/// - A top-level `include:` (one file name or a list) names files relative to the including
///   file; they are loaded recursively and merged first, in the order given. A file including
///   itself, directly or through others, is an error naming the chain.
/// - Duplicate keys within one YAML map, YAML syntax errors, a top level that is not a map,
///   a second document in a file, text that is not UTF-8 and files that cannot be read throw
///   InputError with file and line (yaml_tree.hpp). Only regular files of at most
///   k_max_input_file_bytes are read (core/input_file.hpp); includes nest at most
///   k_max_include_depth files deep; one load converts at most k_max_config_nodes nodes, nested
///   at most k_max_config_depth levels.
/// - `named_at`, when given, is the key of another file that named this one (a problem file's
///   `mission:`): a file that cannot be read is reported there.
/// - A top-level `set:` map of key paths to values ({"phases[1].end.time": 12 s, ...}) is
///   applied after the file's own keys (and so after its includes), entry by entry, exactly
///   as `--set` overrides are: a file can restate an included mission with a few changes
///   (the optimised missions that `simspace optimize` writes are such files).
/// The caller reads the tree and then calls `require_all_used()` on it.
ConfigNode load_config(const std::filesystem::path& file,
                       std::span<const std::string> set_overrides = {},
                       const SourceLocation& named_at = {});

/// As `load_config`, from YAML text that is reported (and resolves its includes) as if it had
/// been read from `file_name`.
ConfigNode parse_config(std::string_view yaml_text, const std::filesystem::path& file_name,
                        std::span<const std::string> set_overrides = {});

/// Applies one override "key.path=value" to `root`, e.g. "launch.azimuth=140 deg",
/// "phases[1].end.time=12 s", "guidance={law: linear_tangent}". The path is keys separated by
/// '.', each optionally followed by sequence indices "[i]" or element names "[name]" (the
/// element of a sequence of maps whose `name` is that, e.g. "phases[coast].end.apogee"); the value is parsed as YAML and
/// merged over what is there (a map value merges key by key). Missing keys are created;
/// an index out of range, a key under a scalar or sequence, or a malformed path throws
/// InputError at file "<command line>", key the path. New nodes carry that location too.
void apply_override(ConfigNode& root, std::string_view assignment);

/// The node at key path `path` ("a.b[2].c", the syntax of `apply_override`) in `root`,
/// creating missing map keys as nulls located at `where`. Throws InputError (at `where`, key
/// the path) for a malformed path, an index out of range or a key under a scalar or sequence.
ConfigNode& node_at_path(ConfigNode& root, std::string_view path, const SourceLocation& where);

/// `path` with every element named by `[name]` replaced by its index (`phases[coast].end` ->
/// `phases[11].end`): the form whose indices say which phase a key belongs to. InputError (at
/// `where`) for a name no element of its sequence has.
std::string canonical_path(ConfigNode& root, std::string_view path, const SourceLocation& where);

/// One column of a CSV table, converted to SI.
struct CsvColumn {
  std::string name;               ///< header name without its unit, e.g. "altitude"
  std::string unit;               ///< unit as written in the header, e.g. "ft"; "" when none
  Dimension dim;                  ///< dimension of `unit`; dimensionless when there is none
  std::vector<double> values_si;  ///< one value per row, in the SI unit of `dim`
};

/// A table read from CSV: named columns of numbers in SI units, rows in file order, with the
/// file line of every row so that later checks (monotonic axes, ranges) can point at it.
class CsvTable {
 public:
  /// A table from `file`; `row_lines[i]` is the 1-based line of row i in the file.
  CsvTable(std::string file, int header_line, std::vector<CsvColumn> columns,
           std::vector<int> row_lines);

  /// The file the table came from.
  const std::string& file() const noexcept { return file_; }
  /// Number of data rows.
  std::size_t rows() const noexcept { return row_lines_.size(); }
  /// The 1-based file line of data row `row` (0-based).
  int line(std::size_t row) const { return row_lines_.at(row); }
  /// The columns in header order.
  std::span<const CsvColumn> columns() const noexcept { return columns_; }
  /// True if a column is called `name`.
  bool has(std::string_view name) const noexcept;
  /// The column called `name`; throws InputError at the header line naming the columns present.
  const CsvColumn& column(std::string_view name) const;
  /// The SI values of column `name`, whose unit must have dimension `expected` (a column without
  /// a unit is taken as SI). Throws InputError at the header line otherwise.
  std::span<const double> values(std::string_view name, const Dimension& expected) const;

 private:
  std::string file_;
  int header_line_;
  std::vector<CsvColumn> columns_;
  std::vector<int> row_lines_;
};

/// Reads a CSV table from `file`. The first line that is neither blank nor a comment (first
/// non-space character '#') is the header, one "name [unit]" per column (the unit is optional,
/// see docs/units.md); each later such line is a row of plain numbers, converted to SI with the
/// column's unit. A bad number, a ragged row, an unknown unit, a duplicate or empty column name,
/// a missing header, a NUL byte (a binary file) or text that is not UTF-8 throws InputError with
/// file and line. A file that cannot be read (core/input_file.hpp: only regular files, at most
/// k_max_input_file_bytes) is reported at `named_at`, the key that named it, when given.
CsvTable load_csv(const std::filesystem::path& file, const SourceLocation& named_at = {});

/// As `load_csv`, from text reported as coming from `file_name`.
CsvTable parse_csv(std::string_view text, const std::string& file_name);

}  // namespace simspace::io
