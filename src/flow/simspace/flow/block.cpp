#include "simspace/flow/block.hpp"

#include <algorithm>
#include <cctype>

#include "simspace/core/error.hpp"

namespace simspace::flow {

Block::Block(std::string name) : name_(std::move(name)) {
  const bool has_space = std::any_of(name_.begin(), name_.end(), [](char c) {
    return std::isspace(static_cast<unsigned char>(c)) != 0;
  });
  if (name_.empty() || has_space) {
    throw InputError("block '" + name_ + "'", "expected a non-empty name without white space");
  }
}

Block::~Block() = default;

void Block::do_evaluate_tangent(double, const RowVecX&, const Workspace&, TangentWorkspace&) const {
  throw InputError(name_, "the block has no exact tangent (has_exact_tangent() is false)");
}

void Block::throw_small_workspace(const Workspace& ws) const {
  throw InputError(name_, "the workspace has " + std::to_string(ws.count()) +
                              " variables but the block uses variable index " +
                              std::to_string(variables_needed_ - 1) +
                              "; was it built from another registry?");
}

VarId Block::declare_read(VarId id) {
  return declare(id, reads_, "reads");
}

VarId Block::declare_write(VarId id) {
  return declare(id, writes_, "writes");
}

VarId Block::declare(VarId id, std::vector<VarId>& list, const char* what) {
  const std::string key = name_ + "." + what;
  if (id.index == VarId::k_invalid) throw InputError(key, "expected a valid VarId");
  if (std::find(list.begin(), list.end(), id) != list.end()) {
    throw InputError(key, "variable " + std::to_string(id.index) + " declared twice");
  }
  list.push_back(id);
  variables_needed_ = std::max(variables_needed_, id.index + 1);
  return id;
}

}  // namespace simspace::flow
