#include "simspace/flow/sequencer.hpp"

#include <algorithm>
#include <limits>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::flow {

namespace {

constexpr std::size_t k_none = std::numeric_limits<std::size_t>::max();

using Adjacency = std::vector<std::vector<std::size_t>>;

/// The input as integers: variables numbered by first appearance (blocks in input order,
/// reads before writes), each block's reads and writes without repeats.
struct Problem {
  std::vector<std::string> names;     // variable -> name
  Adjacency reads;                    // block -> variables read
  Adjacency writes;                   // block -> variables written
  std::vector<std::size_t> writer;    // variable -> the block writing it, or k_none
  std::vector<bool> initially_known;  // variable -> in I_0
  std::vector<std::size_t> involved;  // variable -> number of blocks j with it in S_j (eq. 38)
};

class Interner {
 public:
  std::size_t id(const std::string& name, const std::string& key) {
    if (name.empty()) throw InputError(key, "expected a non-empty variable name");
    const auto [it, inserted] = ids_.try_emplace(name, names_.size());
    if (inserted) names_.push_back(name);
    return it->second;
  }
  std::vector<std::string> take_names() { return std::move(names_); }

 private:
  std::map<std::string, std::size_t, std::less<>> ids_;
  std::vector<std::string> names_;
};

void push_unique(std::vector<std::size_t>& list, std::size_t value) {
  if (std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

bool contains(const std::vector<std::size_t>& list, std::size_t value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

void check_block_names(std::span<const BlockSignature> blocks) {
  std::set<std::string, std::less<>> seen;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::string& name = blocks[b].name;
    if (name.empty()) {
      throw InputError("blocks[" + std::to_string(b) + "].name", "expected a non-empty name");
    }
    if (!seen.insert(name).second) throw InputError(name, "block name used twice");
  }
}

Problem intern(std::span<const BlockSignature> blocks,
               const std::set<std::string>& initially_known) {
  check_block_names(blocks);
  Interner interner;
  Problem p;
  p.reads.resize(blocks.size());
  p.writes.resize(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (const std::string& v : blocks[b].reads) {
      push_unique(p.reads[b], interner.id(v, blocks[b].name + ".reads"));
    }
    for (const std::string& v : blocks[b].writes) {
      push_unique(p.writes[b], interner.id(v, blocks[b].name + ".writes"));
    }
  }
  p.names = interner.take_names();
  p.writer.assign(p.names.size(), k_none);
  p.involved.assign(p.names.size(), 0);
  p.initially_known.resize(p.names.size());
  for (std::size_t v = 0; v < p.names.size(); ++v) {
    p.initially_known[v] = initially_known.count(p.names[v]) != 0;
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::string key = blocks[b].name + ".writes";
    for (const std::size_t v : p.writes[b]) {
      if (p.initially_known[v]) {
        throw InputError(key, "variable '" + p.names[v] +
                                  "' is initially known (in I_0); a block may not write it");
      }
      if (p.writer[v] != k_none) {
        throw InputError(key, "variable '" + p.names[v] + "' is also written by block '" +
                                  blocks[p.writer[v]].name + "'; a variable has one writer");
      }
      p.writer[v] = b;
      ++p.involved[v];
    }
    for (const std::size_t v : p.reads[b]) {
      if (!contains(p.writes[b], v)) ++p.involved[v];  // S_j is a set: count v once per block
    }
  }
  return p;
}

/// Eq. 38-39: the residual R = M \ I_0, most-involved first, ties by first appearance.
std::vector<std::size_t> residual_order(const Problem& p) {
  std::vector<std::size_t> order;
  for (std::size_t v = 0; v < p.names.size(); ++v) {
    if (!p.initially_known[v]) order.push_back(v);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p.involved[a] > p.involved[b]; });
  return order;
}

/// Strongly connected components (Tarjan 1972, "Depth-first search and linear graph
/// algorithms", SIAM J. Comput. 1(2)) of the nodes flagged in `active`.
class Components {
 public:
  Components(const Adjacency& edges, const std::vector<bool>& active)
      : edges_(edges), index_(edges.size(), k_none), low_(edges.size()), on_stack_(edges.size()) {
    component_of.assign(edges.size(), k_none);
    for (std::size_t n = 0; n < edges.size(); ++n) {
      if (active[n] && index_[n] == k_none) visit(n);
    }
  }
  std::vector<std::vector<std::size_t>> members;  // component -> nodes
  std::vector<std::size_t> component_of;          // node -> component, k_none if inactive

 private:
  void visit(std::size_t n) {
    index_[n] = low_[n] = next_index_++;
    stack_.push_back(n);
    on_stack_[n] = true;
    for (const std::size_t m : edges_[n]) {
      if (index_[m] == k_none) {
        visit(m);
        low_[n] = std::min(low_[n], low_[m]);
      } else if (on_stack_[m]) {
        low_[n] = std::min(low_[n], index_[m]);
      }
    }
    if (low_[n] != index_[n]) return;
    std::vector<std::size_t>& component = members.emplace_back();
    std::size_t m = k_none;
    do {
      m = stack_.back();
      stack_.pop_back();
      on_stack_[m] = false;
      component_of[m] = members.size() - 1;
      component.push_back(m);
    } while (m != n);
    std::sort(component.begin(), component.end());
  }

  const Adjacency& edges_;
  std::vector<std::size_t> index_, low_;
  std::vector<bool> on_stack_;
  std::vector<std::size_t> stack_;
  std::size_t next_index_ = 0;
};

/// The ordering of eq. 40 with the loop breaking of §2.6, as a small state machine.
class Scheduler {
 public:
  Scheduler(const Problem& p, const std::vector<std::size_t>& order, SequencePlan& plan)
      : p_(p),
        plan_(plan),
        rank_(p.names.size(), k_none),
        known_(p.initially_known),
        scheduled_(p.reads.size(), false),
        stale_(p.reads.size()) {
    for (std::size_t i = 0; i < order.size(); ++i) rank_[order[i]] = i;
    for (std::size_t v = 0; v < p.names.size(); ++v) {
      if (!known_[v] && p.writer[v] == k_none) known_[v] = true;  // an unresolved input
    }
  }

  void run() {
    while (plan_.block_order.size() < p_.reads.size()) {
      const std::size_t next = next_ready();
      if (next == k_none) {
        break_a_loop();
        continue;
      }
      scheduled_[next] = true;
      plan_.block_order.push_back(next);
      for (const std::size_t v : p_.writes[next]) known_[v] = true;
    }
    plan_.previous_step_reads.resize(p_.reads.size());
    for (std::size_t b = 0; b < p_.reads.size(); ++b) {
      for (const std::size_t v : stale_[b]) plan_.previous_step_reads[b].push_back(p_.names[v]);
    }
  }

 private:
  bool satisfied(std::size_t b, std::size_t v) const { return known_[v] || contains(stale_[b], v); }

  bool ready(std::size_t b) const {
    return std::all_of(p_.reads[b].begin(), p_.reads[b].end(),
                       [&](std::size_t v) { return satisfied(b, v); });
  }

  /// Eq. 40: the position in A of the block's earliest output (k_none for a block without one).
  std::size_t key(std::size_t b) const {
    std::size_t best = k_none;
    for (const std::size_t v : p_.writes[b]) best = std::min(best, rank_[v]);
    return best;
  }

  /// Among the ready blocks, the one whose output comes first in A; ties (only blocks without
  /// outputs can tie) by input index.
  std::size_t next_ready() const {
    std::size_t best = k_none;
    for (std::size_t b = 0; b < p_.reads.size(); ++b) {
      if (scheduled_[b] || !ready(b)) continue;
      if (best == k_none || key(b) < key(best)) best = b;
    }
    return best;
  }

  /// No block is ready, so every unscheduled block waits for an output of another unscheduled
  /// block: the waits form loops. Among the loops nothing else feeds (source components of
  /// the wait graph), take the earliest variable in A that one of their blocks waits for from
  /// inside its own loop, and let the readers in that loop take it from the previous step.
  void break_a_loop() {
    Adjacency waits(p_.reads.size());
    for (std::size_t r = 0; r < p_.reads.size(); ++r) {
      if (scheduled_[r]) continue;
      for (const std::size_t v : p_.reads[r]) {
        if (!satisfied(r, v)) waits[p_.writer[v]].push_back(r);
      }
    }
    std::vector<bool> active(p_.reads.size());
    for (std::size_t b = 0; b < active.size(); ++b) active[b] = !scheduled_[b];
    const Components c(waits, active);
    std::vector<bool> fed(c.members.size(), false);
    for (std::size_t w = 0; w < waits.size(); ++w) {
      for (const std::size_t r : waits[w]) {
        if (c.component_of[w] != c.component_of[r]) fed[c.component_of[r]] = true;
      }
    }
    std::size_t breaker = k_none;
    for (std::size_t r = 0; r < p_.reads.size(); ++r) {
      if (scheduled_[r] || fed[c.component_of[r]]) continue;
      for (const std::size_t v : p_.reads[r]) {
        if (satisfied(r, v) || c.component_of[p_.writer[v]] != c.component_of[r]) continue;
        if (breaker == k_none || rank_[v] < rank_[breaker]) breaker = v;
      }
    }
    if (breaker == k_none) {
      throw std::logic_error("plan_sequence: no block is ready and no loop was found");
    }
    const std::size_t loop = c.component_of[p_.writer[breaker]];
    for (const std::size_t r : c.members[loop]) {
      if (contains(p_.reads[r], breaker) && !satisfied(r, breaker)) stale_[r].push_back(breaker);
    }
    plan_.previous_step_values.push_back(p_.names[breaker]);
  }

  const Problem& p_;
  SequencePlan& plan_;
  std::vector<std::size_t> rank_;  // variable -> position in A, k_none for I_0
  std::vector<bool> known_;        // variable -> has its value for the current step
  std::vector<bool> scheduled_;    // block -> already in the order
  Adjacency stale_;                // block -> variables it takes from the previous step
};

/// The loops of the whole computation: components of "writer -> reader" that contain a cycle.
std::vector<std::vector<std::size_t>> find_loops(const Problem& p) {
  Adjacency feeds(p.reads.size());
  for (std::size_t r = 0; r < p.reads.size(); ++r) {
    for (const std::size_t v : p.reads[r]) {
      if (p.writer[v] != k_none) feeds[p.writer[v]].push_back(r);
    }
  }
  const Components c(feeds, std::vector<bool>(p.reads.size(), true));
  std::vector<std::vector<std::size_t>> loops;
  for (const std::vector<std::size_t>& members : c.members) {
    const std::size_t b = members.front();
    if (members.size() > 1 || contains(feeds[b], b)) loops.push_back(members);
  }
  std::sort(loops.begin(), loops.end());
  return loops;
}

std::string join(const std::vector<std::string>& items, const std::string& if_empty) {
  if (items.empty()) return if_empty;
  std::string out = items.front();
  for (std::size_t i = 1; i < items.size(); ++i) out += ", " + items[i];
  return out;
}

/// Appends "label item, item, ...\n" ("none" for no items). Appending piecewise also keeps
/// GCC 12 from a -Wrestrict false positive on "literal" + std::string temporaries.
void append_list(std::string& out, std::string_view label, const std::vector<std::string>& items) {
  out += label;
  out += join(items, "none");
  out += '\n';
}

void check_index(std::size_t b, std::size_t count) {
  if (b >= count) {
    throw InputError("plan", "block index " + std::to_string(b) + " out of range (there are " +
                                 std::to_string(count) + " blocks)");
  }
}

}  // namespace

SequencePlan plan_sequence(std::span<const BlockSignature> blocks,
                           const std::set<std::string>& initially_known) {
  const Problem p = intern(blocks, initially_known);
  const std::vector<std::size_t> order = residual_order(p);
  SequencePlan plan;
  for (const std::size_t v : order) {
    plan.variable_order.push_back(p.names[v]);
    if (p.writer[v] == k_none) plan.unresolved_inputs.push_back(p.names[v]);
  }
  Scheduler(p, order, plan).run();
  plan.loops = find_loops(p);
  return plan;
}

std::string format_plan(const SequencePlan& plan, std::span<const BlockSignature> blocks) {
  const std::size_t width = std::to_string(plan.block_order.size()).size();
  std::string out = "block order (eq. 40):\n";
  for (std::size_t i = 0; i < plan.block_order.size(); ++i) {
    const std::size_t b = plan.block_order[i];
    check_index(b, blocks.size());
    std::vector<std::string> reads = blocks[b].reads;
    if (b < plan.previous_step_reads.size()) {
      for (std::string& r : reads) {
        const auto& stale = plan.previous_step_reads[b];
        if (std::find(stale.begin(), stale.end(), r) != stale.end()) r += "[prev]";
      }
    }
    const std::string number = std::to_string(i + 1);
    out += std::string(2 + width - number.size(), ' ') + number + ". " + blocks[b].name + ": " +
           join(reads, "(nothing)") + " -> " + join(blocks[b].writes, "(nothing)") + "\n";
  }
  append_list(out, "variable order A (eq. 38-39): ", plan.variable_order);
  append_list(out, "previous-step values (need initial values): ", plan.previous_step_values);
  append_list(out, "unresolved inputs (need values): ", plan.unresolved_inputs);
  std::vector<std::string> loops;
  for (const std::vector<std::size_t>& loop : plan.loops) {
    std::vector<std::string> names;
    for (const std::size_t b : loop) {
      check_index(b, blocks.size());
      names.push_back(blocks[b].name);
    }
    std::string& text = loops.emplace_back("{");
    text += join(names, "");
    text += '}';
  }
  append_list(out, "loops: ", loops);
  return out;
}

std::vector<BlockSignature> signatures(std::span<const Block* const> blocks,
                                       const VariableRegistry& registry) {
  std::vector<BlockSignature> out;
  out.reserve(blocks.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (blocks[b] == nullptr) {
      throw InputError("blocks[" + std::to_string(b) + "]", "expected a block, got null");
    }
    BlockSignature& s = out.emplace_back();
    s.name = blocks[b]->name();
    for (const VarId id : blocks[b]->reads()) s.reads.push_back(registry.name(id));
    for (const VarId id : blocks[b]->writes()) s.writes.push_back(registry.name(id));
  }
  return out;
}

namespace {

/// The cache key of a planning problem: every input of plan_sequence as integers (variable
/// ids, with a hash of the registry's names and sizes; block names by hash) with the list
/// lengths, so that equal keys mean equal problems.
std::vector<std::size_t> plan_key(std::span<const Block* const> blocks,
                                  const VariableRegistry& registry,
                                  std::span<const VarId> initially_known) {
  std::vector<std::size_t> key;
  std::size_t names = registry.count();
  for (const VariableInfo& v : registry) {
    names = (names * 1099511628211ULL) ^ std::hash<std::string>{}(v.name) ^ v.size;
  }
  key.push_back(names);
  key.push_back(blocks.size());
  for (const Block* b : blocks) {
    if (b == nullptr) return {};  // not cached: signatures() reports it
    key.push_back(std::hash<std::string>{}(b->name()));
    key.push_back(b->reads().size());
    for (const VarId id : b->reads()) key.push_back(id.index);
    key.push_back(b->writes().size());
    for (const VarId id : b->writes()) key.push_back(id.index);
  }
  std::vector<std::size_t> known;
  for (const VarId id : initially_known) known.push_back(id.index);
  std::sort(known.begin(), known.end());
  key.push_back(known.size());
  key.insert(key.end(), known.begin(), known.end());
  return key;
}

struct KeyHash {
  std::size_t operator()(const std::vector<std::size_t>& key) const noexcept {
    std::size_t h = key.size();
    for (const std::size_t k : key) h = (h ^ k) * 1099511628211ULL;
    return h;
  }
};

/// Plans already made, shared by every Sequence of the process.
class PlanCache {
 public:
  std::shared_ptr<const Sequence::Planned> find(const std::vector<std::size_t>& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = plans_.find(key);
    return it == plans_.end() ? nullptr : it->second;
  }
  void insert(std::vector<std::size_t> key, std::shared_ptr<const Sequence::Planned> plan) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (plans_.size() >= k_capacity) plans_.clear();  // a bound, not an eviction policy
    plans_.emplace(std::move(key), std::move(plan));
  }

 private:
  static constexpr std::size_t k_capacity = 1024;  // phases of many different missions
  std::mutex mutex_;
  std::unordered_map<std::vector<std::size_t>, std::shared_ptr<const Sequence::Planned>, KeyHash>
      plans_;
};

PlanCache& plan_cache() {
  static PlanCache cache;
  return cache;
}

std::shared_ptr<const Sequence::Planned> make_plan(std::span<const Block* const> blocks,
                                                   const VariableRegistry& registry,
                                                   std::span<const VarId> initially_known) {
  auto planned = std::make_shared<Sequence::Planned>();
  planned->signatures = signatures(blocks, registry);
  std::set<std::string> known;
  for (const VarId id : initially_known) known.insert(registry.name(id));
  planned->plan = plan_sequence(planned->signatures, known);
  return planned;
}

}  // namespace

Sequence::Sequence(std::span<const Block* const> blocks, const VariableRegistry& registry,
                   std::span<const VarId> initially_known)
    : variable_count_(registry.count()), total_size_(registry.total_size()) {
  std::vector<std::size_t> key = plan_key(blocks, registry, initially_known);
  if (!key.empty()) planned_ = plan_cache().find(key);
  if (!planned_) {
    planned_ = make_plan(blocks, registry, initially_known);
    if (!key.empty()) plan_cache().insert(std::move(key), planned_);
  }
  ordered_.reserve(planned_->plan.block_order.size());
  for (const std::size_t b : planned_->plan.block_order) ordered_.push_back(blocks[b]);
}

std::vector<const Block*> Sequence::blocks_for(std::span<const VarId> outputs) const {
  if (!plan().previous_step_values.empty()) return ordered_;
  std::vector<bool> wanted(variable_count_, false);
  for (const VarId id : outputs) wanted.at(id.index) = true;
  std::vector<const Block*> needed;
  for (auto b = ordered_.rbegin(); b != ordered_.rend(); ++b) {
    const auto& writes = (*b)->writes();
    if (std::none_of(writes.begin(), writes.end(), [&](VarId w) { return wanted[w.index]; })) {
      continue;
    }
    needed.push_back(*b);
    for (const VarId r : (*b)->reads()) wanted[r.index] = true;
  }
  std::reverse(needed.begin(), needed.end());
  return needed;
}

void Sequence::run(double t_s, Workspace& ws) const {
  if (ws.count() != variable_count_ || ws.total_size() != total_size_) {
    throw InputError("workspace", "laid out for " + std::to_string(ws.count()) + " variables (" +
                                      std::to_string(ws.total_size()) +
                                      " doubles), but the sequence was planned for " +
                                      std::to_string(variable_count_) + " (" +
                                      std::to_string(total_size_) + ")");
  }
  for (const Block* block : ordered_) block->evaluate(t_s, ws);
}

}  // namespace simspace::flow
