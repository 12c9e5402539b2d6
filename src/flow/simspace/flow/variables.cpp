#include "simspace/flow/variables.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

#include "simspace/core/error.hpp"

namespace simspace::flow {

namespace {

/// Edit distance (insertions, deletions, substitutions), used only to suggest a name.
std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool has_space(std::string_view s) {
  return std::any_of(s.begin(), s.end(),
                     [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; });
}

[[noreturn]] void throw_foreign(VarId id, std::size_t count) {
  throw InputError("VarId", "index " + std::to_string(id.index) +
                                " does not name a variable of this registry (it has " +
                                std::to_string(count) + ")");
}

}  // namespace

VarId VariableRegistry::add(std::string name, int size, std::string unit, std::string description) {
  if (name.empty() || has_space(name)) {
    throw InputError("variable '" + name + "'", "expected a non-empty name without white space");
  }
  if (contains(name)) {
    throw InputError(name, "variable declared twice; names must be unique");
  }
  if (size < 1) {
    throw InputError(name, "expected a size of at least 1 double, got " + std::to_string(size));
  }
  const auto n = static_cast<std::size_t>(size);
  variables_.push_back(
      VariableInfo{std::move(name), total_size_, n, std::move(unit), std::move(description)});
  total_size_ += n;
  return VarId{variables_.size() - 1};
}

void VariableRegistry::allow_undefined(VarId id) {
  info(id);  // validates the handle
  variables_[id.index].may_be_undefined = true;
}

bool VariableRegistry::contains(std::string_view name) const noexcept {
  return std::any_of(variables_.begin(), variables_.end(),
                     [&](const VariableInfo& v) { return v.name == name; });
}

VarId VariableRegistry::find(std::string_view name) const {
  std::size_t best = VarId::k_invalid;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    if (variables_[i].name == name) return VarId{i};
    const std::size_t d = levenshtein(name, variables_[i].name);
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  std::string message = "unknown variable";
  if (best != VarId::k_invalid) message += "; did you mean '" + variables_[best].name + "'?";
  throw InputError(std::string(name), message);
}

const VariableInfo& VariableRegistry::info(VarId id) const {
  if (id.index >= variables_.size()) throw_foreign(id, variables_.size());
  return variables_[id.index];
}

Workspace::Workspace(const VariableRegistry& registry)
    : values_(registry.total_size(), std::numeric_limits<double>::quiet_NaN()) {
  slots_.reserve(registry.count());
  for (const VariableInfo& v : registry) slots_.push_back(Slot{v.offset, v.size});
}

void Workspace::throw_foreign(VarId id) const {
  flow::throw_foreign(id, slots_.size());
}

void Workspace::throw_not_scalar(VarId id, std::size_t size) {
  throw InputError("VarId", "variable " + std::to_string(id.index) + " has " +
                                std::to_string(size) + " doubles, not a scalar; use view()");
}

void Workspace::throw_no_discrete() {
  throw NumericalError("a block read the discrete state of a workspace that has none");
}

}  // namespace simspace::flow
