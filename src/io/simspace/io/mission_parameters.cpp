#include "simspace/io/mission_parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/quantity.hpp"

namespace simspace::io {
namespace {

/// The index i of a key path "phases[i]...", or -1.
long phase_of_key(const std::string& key) {
  constexpr std::string_view prefix = "phases[";
  if (key.rfind(prefix, 0) != 0) return -1;
  long index = -1;
  const char* first = key.data() + prefix.size();
  const auto [end, ec] = std::from_chars(first, key.data() + key.size(), index);
  if (ec != std::errc() || end == key.data() + key.size() || *end != ']') return -1;
  return index;
}

}  // namespace

MissionParameters::MissionParameters(ConfigNode tree, std::vector<std::string> keys,
                                     std::string source, std::shared_ptr<SharedModels> shared)
    : tree_(std::move(tree)), source_(std::move(source)), shared_(std::move(shared)) {
  if (!shared_) shared_ = std::make_shared<SharedModels>();
  for (std::string& key : keys) {
    const SourceLocation where{source_, 0, key};
    Handle h;
    h.node = &node_at_path(tree_, key, where);
    if (!h.node->is_scalar()) {
      throw InputError(where, "the mission's value at " + key + " is not a single number");
    }
    h.phase = phase_of_key(canonical_path(tree_, key, where));
    h.value = std::numeric_limits<double>::quiet_NaN();
    h.key = std::move(key);
    handles_.push_back(std::move(h));
  }
  build_ = build_mission_parts(tree_, shared_.get());
  // After the build, which reported any key the mission does not read: reading the text now
  // marks nothing that could hide one.
  for (Handle& h : handles_) {
    h.unit = exact_si_unit(h.node->as_string(), h.node->where());
  }
  dirty_phases_.reserve(handles_.size());
}

std::shared_ptr<const sim::MissionConfig> MissionParameters::apply(
    std::span<const double> values_si) {
  if (values_si.size() != handles_.size()) {
    throw InputError(source_, fmt::format("expected {} values, got {}", handles_.size(),
                                          values_si.size()));
  }
  bool whole = false;
  dirty_phases_.clear();
  for (std::size_t i = 0; i < handles_.size(); ++i) {
    Handle& h = handles_[i];
    if (values_si[i] == h.value) continue;  // bit-equal (NaN before the first apply)
    h.node->merge(ConfigNode::make_scalar(exact_text(values_si[i], h.unit),
                                          SourceLocation{source_, 0, h.key}));
    h.value = values_si[i];
    if (h.phase < 0) {
      whole = true;
    } else if (std::find(dirty_phases_.begin(), dirty_phases_.end(),
                         static_cast<std::size_t>(h.phase)) == dirty_phases_.end()) {
      dirty_phases_.push_back(static_cast<std::size_t>(h.phase));
    }
  }
  try {
    rebuild(whole);
  } catch (...) {
    // The tree holds values the mission does not: forget them, so that the next apply writes
    // and builds again whatever it is given.
    for (Handle& h : handles_) h.value = std::numeric_limits<double>::quiet_NaN();
    throw;
  }
  return build_.mission;
}

double MissionParameters::value_si(std::size_t i) const {
  const Handle& h = handles_.at(i);
  return parse_quantity(h.node->as_string(), h.node->where()).value_si;
}

double MissionParameters::value_si(std::size_t i, std::string_view text) const {
  const Handle& h = handles_.at(i);
  const SourceLocation where{source_, 0, h.key};
  const Quantity now = parse_quantity(h.node->as_string(), h.node->where());
  return now.has_unit ? parse_quantity(text, now.dim, where) : parse_quantity(text, where).value_si;
}

void MissionParameters::rebuild(bool whole) {
  if (whole) {
    build_ = build_mission_parts(tree_, shared_.get());
    return;
  }
  if (dirty_phases_.empty()) return;
  auto mission = std::make_shared<sim::MissionConfig>(*build_.mission);
  for (std::size_t p : dirty_phases_) mission->phases.at(p) = rebuild_phase(tree_, build_, p);
  build_.mission = std::move(mission);
}

}  // namespace simspace::io
