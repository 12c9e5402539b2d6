#pragma once
/// Small pieces shared by the mission-file readers (docs/mission-format.md): choosing a model by
/// name, reading vectors written as maps of named components, and giving the errors of models
/// built in code (which know only a key) the file and line of the input that made them.

#include <array>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_node.hpp"
#include "simspace/io/input_ranges.hpp"
#include "simspace/math/types.hpp"

namespace simspace::io {

/// A model chosen in a mission file, written either as a bare name (`gravity: j2`) or as a map
/// with one key, the name, whose value holds the model's parameters (`gravity: {zonal: {...}}`).
struct ModelChoice {
  std::string name;                    ///< the chosen name, one of the valid names
  const ConfigNode* params = nullptr;  ///< the parameters; nullptr for the bare-name form
  const ConfigNode* node = nullptr;    ///< the node the choice was written in (for errors)
  /// A null node at the choice's location, read as an empty map for the bare-name form.
  ConfigNode no_params;
};

/// Reads a model choice from `node`, whose name must be one of `names`. `extra_keys` are keys
/// allowed beside the model's key in the map form (e.g. "spin" beside a steering law); they are
/// left unread for the caller. Throws InputError at the node for an unknown name (listing the
/// valid ones), a map with no model key or with two.
ModelChoice read_choice(const ConfigNode& node, std::initializer_list<std::string_view> names,
                        std::initializer_list<std::string_view> extra_keys = {});

/// Throws InputError at `node` if the choice has parameters: for models that take none.
void require_no_params(const ModelChoice& choice);

/// The parameters of a choice as a map to read keys from; `choice.no_params` (an empty map at
/// the choice's location) for the bare-name form. Valid as long as `choice`.
const ConfigNode& params_or_empty(const ModelChoice& choice);

/// A vector written as a map of its three named components (e.g. {x: .., y: .., z: ..} or
/// {north: .., east: .., down: ..}), each a quantity of dimension `dim` converted to SI. A
/// missing component is 0. Throws InputError for a node that is not a map.
Vec3 read_vec3(const ConfigNode& node, const std::array<std::string_view, 3>& components,
               const Dimension& dim);

/// As `read_vec3` for the optional `key` of `parent`; zero when the key is absent.
Vec3 read_vec3_or_zero(const ConfigNode& parent, std::string_view key,
                       const std::array<std::string_view, 3>& components, const Dimension& dim);

/// A per-axis value: one quantity for all three body axes, or a map {x, y, z} of quantities
/// (missing components take `fallback_si`). Absent key: `fallback_si` on every axis.
Vec3 read_axes(const ConfigNode& parent, std::string_view key, const Dimension& dim,
               double fallback_si);

/// A list of names (a sequence of strings, or one string); empty when `key` is absent.
std::vector<std::string> read_names(const ConfigNode& parent, std::string_view key);

/// Runs `build` (which constructs a model from plain config and may throw InputError keyed only
/// by a name) and rethrows any InputError without a file at the location of `node`, keeping
/// the model's message and its key. Errors that already carry a file pass through unchanged.
template <typename F>
auto located(const ConfigNode& node, F&& build) -> decltype(build()) {
  try {
    return std::forward<F>(build)();
  } catch (const InputError& e) {
    if (!e.where().file.empty()) {
      throw;
    }
    const std::string origin = e.where().key.empty() ? "" : " [" + e.where().key + "]";
    throw InputError(node.where(), e.message() + origin);
  }
}

/// Throws InputError at `node` with `message`.
[[noreturn]] void fail_at(const ConfigNode& node, const std::string& message);

/// The quantity at `node` (of `range.dim`), which must be inside `range`; otherwise InputError at
/// the node: "expected a latitude within [-90 deg, 90 deg], got '100 deg'" (the range in the
/// unit the value was written in).
double read_in(const ConfigNode& node, const Range& range);

/// As `read_in` for the required `key` of `parent`.
double read_in(const ConfigNode& parent, std::string_view key, const Range& range);

/// As `read_in` for an optional `key` of `parent`; `fallback_si` (not checked) when absent.
double read_in_or(const ConfigNode& parent, std::string_view key, const Range& range,
                  double fallback_si);

/// `range` as text with its ends in `unit` (a unit expression; SI when empty): "within
/// [-90 deg, 90 deg]", "> 0 s", ">= 0 kg", "within (0 s, 1e+08 s]".
std::string range_text(const Range& range, std::string_view unit);

/// As `read_vec3` with every component inside `range`.
Vec3 read_vec3_in(const ConfigNode& node, const std::array<std::string_view, 3>& components,
                  const Range& range);

/// As `read_vec3_in` for the optional `key` of `parent`; zero when the key is absent.
Vec3 read_vec3_in_or_zero(const ConfigNode& parent, std::string_view key,
                          const std::array<std::string_view, 3>& components, const Range& range);

/// As `read_axes` with every axis inside `range` (the fallback is not checked).
Vec3 read_axes_in(const ConfigNode& parent, std::string_view key, const Range& range,
                  double fallback_si);

/// Reads the quantity `key` of `parent` (required) and checks it is >= 0 (`allow_zero`) or > 0.
double read_non_negative(const ConfigNode& parent, std::string_view key, const Dimension& dim,
                         bool allow_zero = true);

/// As `read_non_negative` for an optional key with a default already in SI.
double read_non_negative_or(const ConfigNode& parent, std::string_view key, const Dimension& dim,
                            double fallback_si, bool allow_zero = true);

}  // namespace simspace::io
