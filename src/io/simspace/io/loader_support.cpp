#include "simspace/io/loader_support.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "simspace/core/text.hpp"

namespace simspace::io {
namespace {

bool contains(std::initializer_list<std::string_view> list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

/// A value the user wrote, quoted, cut to its first characters and with control bytes
/// escaped (core/text.hpp).
std::string single_quoted(std::string_view text) {
  return quoted_value(text);
}

}  // namespace

void fail_at(const ConfigNode& node, const std::string& message) {
  throw InputError(node.where(), message);
}

ModelChoice read_choice(const ConfigNode& node, std::initializer_list<std::string_view> names,
                        std::initializer_list<std::string_view> extra_keys) {
  const std::string valid = fmt::format("{}", fmt::join(names, ", "));
  ModelChoice out;
  out.node = &node;
  out.no_params = ConfigNode::make_null(node.where());
  if (node.is_scalar()) {
    out.name = node.as_string();
    if (!contains(names, out.name)) {
      fail_at(node, "unknown name " + single_quoted(out.name) + "; expected one of: " + valid);
    }
    return out;
  }
  if (!node.is_map()) {
    fail_at(node, "expected a name or a map {name: parameters}; one of: " + valid);
  }
  // Probe the keys without reading the extra ones, which belong to the caller.
  for (const ConfigNode& entry : node.entries()) {
    if (contains(extra_keys, entry.name())) {
      continue;
    }
    if (!contains(names, entry.name())) {
      throw InputError(entry.where(), "unknown name " + single_quoted(entry.name()) +
                                          "; expected one of: " + valid);
    }
    if (!out.name.empty()) {
      throw InputError(entry.where(), "two models given (" + single_quoted(out.name) + " and " +
                                          single_quoted(entry.name()) + "); choose one");
    }
    out.name = entry.name();
  }
  if (out.name.empty()) {
    fail_at(node, "no model given; expected one of: " + valid);
  }
  out.params = node.find(out.name);
  return out;
}

void require_no_params(const ModelChoice& choice) {
  if (choice.params == nullptr || choice.params->is_null()) {
    return;
  }
  if (choice.params->is_map() && choice.params->size() == 0) {
    return;
  }
  // `hold_attitude: phase_start` style values are handled by their readers; anything else here
  // would be silently ignored, so it is an error.
  fail_at(*choice.params, "'" + choice.name + "' takes no parameters");
}

const ConfigNode& params_or_empty(const ModelChoice& choice) {
  if (choice.params == nullptr) {
    return choice.no_params;
  }
  if (choice.params->is_null()) {
    return *choice.params;
  }
  if (!choice.params->is_map()) {
    fail_at(*choice.params, "expected a map of parameters for '" + choice.name + "'");
  }
  return *choice.params;
}

Vec3 read_vec3(const ConfigNode& node, const std::array<std::string_view, 3>& components,
               const Dimension& dim) {
  if (!node.is_map() && !node.is_null()) {
    fail_at(node,
            fmt::format("expected a map {{{}}} of {}", fmt::join(components, ", "), describe(dim)));
  }
  Vec3 out;
  for (std::size_t i = 0; i < 3; ++i) {
    out[static_cast<int>(i)] = node.quantity_or(components[i], dim, 0.0);
  }
  return out;
}

Vec3 read_vec3_or_zero(const ConfigNode& parent, std::string_view key,
                       const std::array<std::string_view, 3>& components, const Dimension& dim) {
  const ConfigNode* node = parent.find(key);
  return node == nullptr ? Vec3::Zero() : read_vec3(*node, components, dim);
}

Vec3 read_axes(const ConfigNode& parent, std::string_view key, const Dimension& dim,
               double fallback_si) {
  const ConfigNode* node = parent.find(key);
  if (node == nullptr) {
    return Vec3::Constant(fallback_si);
  }
  if (node->is_scalar()) {
    return Vec3::Constant(node->quantity(dim));
  }
  if (!node->is_map()) {
    fail_at(*node, "expected " + describe(dim) + " for every axis, or a map {x, y, z}");
  }
  return Vec3(node->quantity_or("x", dim, fallback_si), node->quantity_or("y", dim, fallback_si),
              node->quantity_or("z", dim, fallback_si));
}

std::vector<std::string> read_names(const ConfigNode& parent, std::string_view key) {
  const ConfigNode* node = parent.find(key);
  std::vector<std::string> out;
  if (node == nullptr || node->is_null()) {
    return out;
  }
  if (node->is_scalar()) {
    out.push_back(node->as_string());
    return out;
  }
  if (!node->is_sequence()) {
    fail_at(*node, "expected a name or a list of names");
  }
  for (const ConfigNode& item : node->items()) {
    out.push_back(item.as_string());
  }
  return out;
}

std::string range_text(const Range& range, std::string_view unit) {
  const double factor = unit.empty() ? 1.0 : parse_unit(unit).factor_to_si;
  const std::string symbol = !unit.empty()                     ? std::string(unit)
                             : range.dim == Dim::dimensionless ? std::string()
                                                               : si_unit(range.dim);
  const auto end = [&](double value_si) {
    return symbol.empty() ? fmt::format("{:g}", value_si / factor)
                          : fmt::format("{:g} {}", value_si / factor, symbol);
  };
  const bool low = std::isfinite(range.min_si);
  const bool high = std::isfinite(range.max_si);
  if (low && high) {
    return fmt::format("within {}{}, {}{}", range.min_open ? "(" : "[", end(range.min_si),
                       end(range.max_si), range.max_open ? ")" : "]");
  }
  if (low) return fmt::format("{} {}", range.min_open ? ">" : ">=", end(range.min_si));
  if (high) return fmt::format("{} {}", range.max_open ? "<" : "<=", end(range.max_si));
  return "finite";
}

double read_in(const ConfigNode& node, const Range& range) {
  const double value = node.quantity(range.dim);
  if (!range.contains(value)) {
    const std::string& text = node.as_string();
    fail_at(node, fmt::format("expected {} {}, got '{}'", range.what,
                              range_text(range, unit_text(text, node.where())), text));
  }
  return value;
}

double read_in(const ConfigNode& parent, std::string_view key, const Range& range) {
  return read_in(parent.at(key, range.what), range);
}

double read_in_or(const ConfigNode& parent, std::string_view key, const Range& range,
                  double fallback_si) {
  const ConfigNode* node = parent.find(key);
  return node == nullptr ? fallback_si : read_in(*node, range);
}

Vec3 read_vec3_in(const ConfigNode& node, const std::array<std::string_view, 3>& components,
                  const Range& range) {
  if (!node.is_map() && !node.is_null()) {
    fail_at(node, fmt::format("expected a map {{{}}} of {}", fmt::join(components, ", "),
                              describe(range.dim)));
  }
  Vec3 out;
  for (std::size_t i = 0; i < 3; ++i) {
    out[static_cast<int>(i)] = read_in_or(node, components[i], range, 0.0);
  }
  return out;
}

Vec3 read_vec3_in_or_zero(const ConfigNode& parent, std::string_view key,
                          const std::array<std::string_view, 3>& components, const Range& range) {
  const ConfigNode* node = parent.find(key);
  return node == nullptr ? Vec3::Zero() : read_vec3_in(*node, components, range);
}

Vec3 read_axes_in(const ConfigNode& parent, std::string_view key, const Range& range,
                  double fallback_si) {
  const ConfigNode* node = parent.find(key);
  if (node == nullptr) {
    return Vec3::Constant(fallback_si);
  }
  if (node->is_scalar()) {
    return Vec3::Constant(read_in(*node, range));
  }
  if (!node->is_map()) {
    fail_at(*node, "expected " + describe(range.dim) + " for every axis, or a map {x, y, z}");
  }
  return Vec3(read_in_or(*node, "x", range, fallback_si),
              read_in_or(*node, "y", range, fallback_si),
              read_in_or(*node, "z", range, fallback_si));
}

double read_non_negative(const ConfigNode& parent, std::string_view key, const Dimension& dim,
                         bool allow_zero) {
  const ConfigNode& node = parent.at(key, describe(dim));
  const double value = node.quantity(dim);
  if (allow_zero ? !(value >= 0.0) : !(value > 0.0)) {
    fail_at(node, fmt::format("expected {} {} 0, got '{}'", describe(dim), allow_zero ? ">=" : ">",
                              node.as_string()));
  }
  return value;
}

double read_non_negative_or(const ConfigNode& parent, std::string_view key, const Dimension& dim,
                            double fallback_si, bool allow_zero) {
  return parent.has(key) ? read_non_negative(parent, key, dim, allow_zero) : fallback_si;
}

}  // namespace simspace::io
