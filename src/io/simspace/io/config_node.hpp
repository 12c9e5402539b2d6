#pragma once
/// A configuration tree read from mission files: maps, sequences, scalars and nulls, each node
/// knowing where it was defined (file, line, dotted key path such as "phases[2].end.altitude").
/// Readers ask typed questions (`node.at("launch").quantity("azimuth", Dim::angle)`) and get SI
/// values or an InputError naming the file, line and key. Every read marks the node used, so that
/// after a mission is built `require_all_used()` turns any key nobody read (a typo, a stale
/// option) into an error instead of a silent no-op (ARCHITECTURE.md, "a key that no phase uses
/// is an error"; the paper's bucket input, §2.6, lets data be superseded but never ignored).
///
/// The usage flags are mutable state in an otherwise read-only tree: one tree belongs to one
/// load and is never shared between threads.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/quantity.hpp"

namespace simspace::io {

/// One node of a configuration tree (see the file comment). Copyable value type.
class ConfigNode {
 public:
  /// What a node holds. A YAML null (`key:` or `~`) reads as an empty map or sequence.
  enum class Kind { null, scalar, sequence, map };

  /// A null node with no location.
  ConfigNode() = default;

  /// A null node defined at `where`.
  static ConfigNode make_null(SourceLocation where);
  /// A scalar holding `text` exactly as written (numbers and units are parsed on access).
  static ConfigNode make_scalar(std::string text, SourceLocation where);
  /// An empty sequence defined at `where`.
  static ConfigNode make_sequence(SourceLocation where);
  /// An empty map defined at `where`.
  static ConfigNode make_map(SourceLocation where);

  // ---- Structure (these do not count as reading the node) ---------------------------------

  /// The kind of value this node holds.
  Kind kind() const noexcept { return kind_; }
  /// True for a YAML null.
  bool is_null() const noexcept { return kind_ == Kind::null; }
  /// True for a scalar (any text, number or not).
  bool is_scalar() const noexcept { return kind_ == Kind::scalar; }
  /// True for a sequence.
  bool is_sequence() const noexcept { return kind_ == Kind::sequence; }
  /// True for a map.
  bool is_map() const noexcept { return kind_ == Kind::map; }
  /// Where the winning definition of this node came from (file, 1-based line, key path).
  const SourceLocation& where() const noexcept { return where_; }
  /// The key of this node in its parent map; empty for the root and for sequence elements.
  const std::string& name() const noexcept { return name_; }
  /// Number of entries of a map or elements of a sequence; 0 for scalars and nulls.
  std::size_t size() const noexcept { return children_.size(); }
  /// True if the node has been read (or marked used) since it was loaded.
  bool used() const noexcept { return used_; }

  // ---- Maps ---------------------------------------------------------------------------------

  /// The value of `key`. Throws InputError at this map's location, with the missing key's path,
  /// "missing key 'x' (keys present: a, b)" if it is absent, or if this node is not a map.
  const ConfigNode& at(std::string_view key) const;
  /// As `at(key)`, with `expected` describing the value in the error: "missing key 'azimuth'
  /// (expected the launch azimuth, an angle)".
  const ConfigNode& at(std::string_view key, std::string_view expected) const;
  /// The value of `key`, or nullptr if absent (a null reads as an empty map). Throws InputError
  /// if this node is not a map.
  const ConfigNode* find(std::string_view key) const;
  /// True if `key` is present. A probe only: neither the key nor its value counts as read.
  /// Throws InputError if this node is not a map (or null).
  bool has(std::string_view key) const;
  /// The entries of a map in file order (each entry's `name()` is its key). Throws InputError if
  /// this node is neither a map nor null.
  std::span<const ConfigNode> entries() const;

  // ---- Sequences ----------------------------------------------------------------------------

  /// Element `index` (0-based) of a sequence. Throws InputError if out of range or not a
  /// sequence.
  const ConfigNode& element(std::size_t index) const;
  /// The elements of a sequence in file order; the key path of each ends in "[i]". Throws
  /// InputError if this node is neither a sequence nor null.
  std::span<const ConfigNode> items() const;

  // ---- Scalars ------------------------------------------------------------------------------

  /// A finite number written without a unit (e.g. "3", "-1.5e3"). Throws InputError otherwise.
  double as_double() const;
  /// An integer within the range of int (e.g. "3", "-12"). Throws InputError otherwise.
  int as_int() const;
  /// "true" or "false" (also "True"/"TRUE"/"False"/"FALSE", the YAML 1.2 core schema).
  bool as_bool() const;
  /// The scalar's text as written. Throws InputError for maps, sequences and nulls.
  const std::string& as_string() const;
  /// A file path; a relative one is resolved against the folder of the file that defined this
  /// node (values from the command line stay relative to the working directory).
  std::filesystem::path as_path() const;
  /// A quantity converted to SI (radians for angles); a plain number is taken as SI. Throws
  /// InputError "expected a speed (m/s), got '3 kg' (a mass)" on a dimension mismatch.
  double quantity(const Dimension& dim) const;
  /// The scalar, which must be one of `choices`; otherwise InputError listing the valid ones.
  std::string as_one_of(std::initializer_list<std::string_view> choices) const;
  /// A sequence of plain numbers.
  std::vector<double> as_vector_double() const;
  /// A sequence of quantities of dimension `dim`, each converted to SI (units may differ).
  std::vector<double> quantity_vector(const Dimension& dim) const;

  /// The scalar read as T, which must be double, int, bool or std::string.
  template <typename T>
  T as() const {
    if constexpr (std::is_same_v<T, double>) {
      return as_double();
    } else if constexpr (std::is_same_v<T, int>) {
      return as_int();
    } else if constexpr (std::is_same_v<T, bool>) {
      return as_bool();
    } else {
      static_assert(std::is_same_v<T, std::string>,
                    "ConfigNode::as<T>: T must be double, int, bool or std::string");
      return as_string();
    }
  }

  // ---- Keyed conveniences on maps -----------------------------------------------------------

  /// `at(key, describe(dim)).quantity(dim)`: the SI value of a required quantity.
  double quantity(std::string_view key, const Dimension& dim) const;
  /// The SI value of `key` if present, else `fallback_si` (already in SI units).
  double quantity_or(std::string_view key, const Dimension& dim, double fallback_si) const;
  /// The value of `key` read as T (see `as<T>`) if present, else `fallback`.
  template <typename T>
  T get_or(std::string_view key, T fallback) const {
    const ConfigNode* node = find(key);
    return node == nullptr ? fallback : node->as<T>();
  }
  /// String form of `get_or`, so that a literal default does not decay to bool.
  std::string get_or(std::string_view key, const char* fallback) const {
    return get_or<std::string>(key, std::string(fallback));
  }
  /// The value of a required `key`, which must be one of `choices`.
  std::string one_of(std::string_view key, std::initializer_list<std::string_view> choices) const;

  // ---- Usage tracking -----------------------------------------------------------------------

  /// Marks this node and everything below it used (for free-form blocks such as `metadata:`).
  void mark_used() const;
  /// Marks the subtree under `key` used if it is present; a no-op otherwise.
  void ignore(std::string_view key) const;
  /// The locations of the nodes below this one that were never read, outermost first and in
  /// file order: a block nobody opened is reported once, by its own key, not leaf by leaf.
  std::vector<SourceLocation> unused() const;
  /// Throws InputError "unknown key 'x': no phase or model uses it" at the first of `unused()`.
  void require_all_used() const;

  // ---- Building (for loaders, overrides and tests) ------------------------------------------

  /// Appends an element to a sequence (a null becomes an empty sequence first); returns it.
  /// The element keeps its own location.
  ConfigNode& append(ConfigNode element);
  /// Sets `key` of a map (a null becomes an empty map first), replacing an existing value in
  /// place or appending a new entry; returns the stored value. `value` keeps its location.
  ConfigNode& set(std::string key, ConfigNode value);
  /// Appends the entry `key` to a map (a null becomes an empty map first) without looking for
  /// it: for a reader that has checked the key is new (a YAML map, whose keys it indexes), so
  /// that a map of many keys is built in linear time. Returns the stored value.
  ConfigNode& append_entry(std::string key, ConfigNode value);
  /// Removes `key` from a map; returns false if it was absent.
  bool erase(std::string_view key);
  /// Mutable access to the value of `key`, or nullptr if absent or this is not a map.
  ConfigNode* find_mutable(std::string_view key);
  /// Mutable access to element `index`, or nullptr if out of range or this is not a sequence.
  ConfigNode* element_mutable(std::size_t index);
  /// Places this node at `where`; the nodes below it keep their files and lines and take the
  /// key paths that follow ("key.name" for map entries, "key[i]" for elements): for a subtree
  /// copied to another place (a YAML alias).
  void relocate(SourceLocation where);
  /// Lays a later definition over this one: two maps merge key by key (recursively, new keys
  /// appended in order), anything else is replaced by `later`, which brings its own location.
  /// This node keeps its name in its parent. Linear in the sizes of the two maps.
  void merge(ConfigNode later);

 private:
  ConfigNode(Kind kind, SourceLocation where) : kind_(kind), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& message) const;
  std::string child_key(std::string_view key) const;
  std::string describe_value() const;
  const std::string& scalar_for(std::string_view expected) const;
  const ConfigNode* lookup(std::string_view key) const;
  void collect_unused(std::vector<SourceLocation>& out) const;

  Kind kind_ = Kind::null;
  SourceLocation where_;
  std::string name_;
  std::string scalar_;
  std::vector<ConfigNode> children_;  // map entries (each with its name_) or sequence elements
  mutable bool used_ = false;
};

}  // namespace simspace::io
