#pragma once
/// The set-theoretic sequencing logic of SIMSPACE II (paper §2.6, eq. 38-40): orders the blocks
/// of the per-step computation so that each block finds its inputs already computed in the
/// same step, names the variables that need values before the first step, and finds the loops
/// of the computation and breaks each by taking one variable from the previous step. See
/// docs/sequencing.md for the algorithm and how it reads the (OCR-garbled) equations.
///
/// The plan is computed once per phase, never per step; Sequence::run is then a flat loop of
/// virtual calls over one array of doubles.

#include <cstddef>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "simspace/flow/block.hpp"
#include "simspace/flow/variables.hpp"

namespace simspace::flow {

/// A block as the sequencer sees it: a name and the names of the variables it reads and writes
/// (the set S_j of §2.6 is reads ∪ writes). A variable listed twice in one list counts once.
struct BlockSignature {
  std::string name;                 ///< unique, non-empty
  std::vector<std::string> reads;   ///< inputs
  std::vector<std::string> writes;  ///< outputs; each variable has at most one writer
};

/// The result of plan_sequence. Indices refer to the input span of signatures.
struct SequencePlan {
  /// Q = <Q_1, Q_2, ...> (eq. 40): every input block once, in the order to evaluate them.
  std::vector<std::size_t> block_order;
  /// A = <a_1, a_2, ...> (eq. 38-39): the residual R = M \ I_0, most-involved variable first;
  /// ties keep the order of first appearance (blocks in input order, reads before writes).
  std::vector<std::string> variable_order;
  /// Loop breakers, in the order they were declared: each is read, by the blocks of its loop,
  /// with the value it had at the end of the previous evaluation, so it needs an initial value.
  std::vector<std::string> previous_step_values;
  /// Per input block (same indexing as the input): the reads it takes from the previous step.
  /// Readers of a breaker outside its loop wait for the value of the current step.
  std::vector<std::vector<std::string>> previous_step_reads;
  /// Read by some block, written by none and not in I_0: these need values from outside (they
  /// are treated as known throughout), in the order of A.
  std::vector<std::string> unresolved_inputs;
  /// The loops of the computation: the strongly connected components of the graph "block w
  /// writes a variable that block r reads" with more than one block or a block reading its
  /// own output. Each lists block indices ascending; loops are sorted by their first index.
  std::vector<std::vector<std::size_t>> loops;
};

/// Orders `blocks` by the set-theoretic sequencing logic (§2.6, eq. 38-40) given the
/// variables that have values at the start of a step, I_0 (`initially_known`: integrator
/// state, time, constants; names not used by any block are ignored).
/// Throws InputError when a block name is empty or repeated, a variable name is empty, a
/// variable is written by two blocks, or a block writes a variable of I_0.
SequencePlan plan_sequence(std::span<const BlockSignature> blocks,
                           const std::set<std::string>& initially_known);

/// The plan as text for `simspace plan`: a numbered list of the blocks in order with
/// "reads -> writes" (a read taken from the previous step is marked "[prev]"), then the
/// variable order A, the previous-step values, the unresolved inputs and the loops.
/// Throws InputError when `plan` refers to blocks `blocks` does not have.
std::string format_plan(const SequencePlan& plan, std::span<const BlockSignature> blocks);

/// The signatures of `blocks` with variable names taken from `registry`. Throws InputError
/// for a null block or a VarId the registry does not know.
std::vector<BlockSignature> signatures(std::span<const Block* const> blocks,
                                       const VariableRegistry& registry);

/// Blocks ordered for running: built once (per phase) from Block objects and their registry,
/// then run(t, ws) evaluates them in plan order with no allocation and no lookups. A plan is
/// a pure function of the blocks' names and declarations, the registry's variable names and
/// I_0, so plans are kept in a process-wide cache (thread-safe, bounded) keyed on exactly
/// these: the runs of an optimisation or a Monte Carlo campaign, which fly the same phases
/// over and over, plan each phase once.
/// The blocks are not owned and must outlive the Sequence.
class Sequence {
 public:
  /// Plans `blocks` (see plan_sequence) with I_0 = `initially_known`. Throws InputError as
  /// plan_sequence and signatures do.
  Sequence(std::span<const Block* const> blocks, const VariableRegistry& registry,
           std::span<const VarId> initially_known);

  /// Evaluates every block once, in plan order, at time `t_s` [s]. Throws InputError when
  /// `ws` was not built from a registry with this sequence's layout.
  void run(double t_s, Workspace& ws) const;

  /// The blocks in evaluation order.
  std::span<const Block* const> blocks() const noexcept { return ordered_; }
  /// The blocks, in evaluation order, that computing `outputs` needs: each block writing one of
  /// them and, in turn, each block writing what those read. Run in this order after the
  /// inputs are loaded, they give `outputs` the values run() gives them (the other variables
  /// keep stale values). Every block when the plan takes values from the previous step (a
  /// loop), whose readers would see a value the subset did not refresh.
  std::vector<const Block*> blocks_for(std::span<const VarId> outputs) const;
  /// The plan the order came from (indices refer to the constructor's `blocks`).
  const SequencePlan& plan() const noexcept { return planned_->plan; }
  /// The signatures the plan was made from (same indexing as the constructor's `blocks`).
  std::span<const BlockSignature> signatures() const noexcept { return planned_->signatures; }
  /// format_plan of this sequence.
  std::string format() const { return format_plan(plan(), signatures()); }

  /// A plan with the signatures it was made from, as the process-wide plan cache keeps it.
  struct Planned {
    std::vector<BlockSignature> signatures;
    SequencePlan plan;
  };

 private:
  std::shared_ptr<const Planned> planned_;
  std::vector<const Block*> ordered_;
  std::size_t variable_count_ = 0;
  std::size_t total_size_ = 0;
};

}  // namespace simspace::flow
