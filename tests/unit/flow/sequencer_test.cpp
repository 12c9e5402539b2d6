#include "simspace/flow/sequencer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::flow {
namespace {

using Names = std::vector<std::string>;
using Indices = std::vector<std::size_t>;

std::vector<std::string> names_in_order(const SequencePlan& plan,
                                        const std::vector<BlockSignature>& blocks) {
  std::vector<std::string> out;
  for (const std::size_t b : plan.block_order) out.push_back(blocks[b].name);
  return out;
}

/// Checks what any plan must satisfy: the order is a permutation of the blocks and each read
/// of each block is initially known, an unresolved input, written by an earlier block, or one
/// of that block's previous-step reads (which must then be a declared previous-step value).
void expect_valid(const SequencePlan& plan, const std::vector<BlockSignature>& blocks,
                  const std::set<std::string>& initially_known) {
  ASSERT_EQ(plan.block_order.size(), blocks.size());
  ASSERT_EQ(plan.previous_step_reads.size(), blocks.size());
  Indices sorted = plan.block_order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i) << "not a permutation";
  std::set<std::string> known = initially_known;
  known.insert(plan.unresolved_inputs.begin(), plan.unresolved_inputs.end());
  const std::set<std::string> breakers(plan.previous_step_values.begin(),
                                       plan.previous_step_values.end());
  for (const std::size_t b : plan.block_order) {
    const Names& stale = plan.previous_step_reads[b];
    for (const std::string& r : blocks[b].reads) {
      const bool from_previous_step = std::find(stale.begin(), stale.end(), r) != stale.end();
      EXPECT_TRUE(known.count(r) != 0 || from_previous_step)
          << "block '" << blocks[b].name << "' reads '" << r << "' before it is computed";
      if (from_previous_step) {
        EXPECT_EQ(breakers.count(r), 1u) << r;
      }
    }
    known.insert(blocks[b].writes.begin(), blocks[b].writes.end());
  }
}

// ---------------------------------------------------------------------------------------------
// Small graphs with known orders.

TEST(PlanSequence, ChainGivenInReverseIsSorted) {
  const std::vector<BlockSignature> blocks{
      {"c", {"y"}, {"z"}}, {"b", {"x"}, {"y"}}, {"a", {"t"}, {"x"}}};
  const SequencePlan plan = plan_sequence(blocks, {"t"});
  EXPECT_EQ(plan.block_order, (Indices{2, 1, 0}));
  EXPECT_TRUE(plan.previous_step_values.empty());
  EXPECT_TRUE(plan.unresolved_inputs.empty());
  EXPECT_TRUE(plan.loops.empty());
  expect_valid(plan, blocks, {"t"});
}

TEST(PlanSequence, DiamondPutsTheJoinLastAndBreaksTheTieByFirstAppearance) {
  // l and r are each in two blocks (eq. 38 ties); l appears first (in "bottom"'s reads), so
  // A = <x, l, r, z> (x is in three blocks) and "left" comes before "right" (eq. 40).
  const std::vector<BlockSignature> blocks{{"bottom", {"l", "r"}, {"z"}},
                                           {"right", {"x"}, {"r"}},
                                           {"left", {"x"}, {"l"}},
                                           {"top", {"t"}, {"x"}}};
  const SequencePlan plan = plan_sequence(blocks, {"t"});
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"top", "left", "right", "bottom"}));
  EXPECT_EQ(plan.variable_order, (Names{"x", "l", "r", "z"}));
  expect_valid(plan, blocks, {"t"});
}

TEST(PlanSequence, IndependentChainsFollowTheEq38Frequency) {
  // u is in three blocks, x in two, y, w and z in one: A = <u, x, y, w, z>. Both chain heads
  // are ready at once; q1 (output u, a_1) goes first, then p1 (x), then by the outputs' ranks.
  const std::vector<BlockSignature> blocks{{"p1", {"k"}, {"x"}},
                                           {"p2", {"x"}, {"y"}},
                                           {"q1", {"k"}, {"u"}},
                                           {"q2", {"u"}, {"w"}},
                                           {"q3", {"u"}, {"z"}}};
  const SequencePlan plan = plan_sequence(blocks, {"k"});
  EXPECT_EQ(plan.variable_order, (Names{"u", "x", "y", "w", "z"}));
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"q1", "p1", "p2", "q2", "q3"}));
  expect_valid(plan, blocks, {"k"});

  // Deterministic: the same input gives the same plan.
  EXPECT_EQ(plan_sequence(blocks, {"k"}).block_order, plan.block_order);

  // Reversed input: frequencies still put q1 then p1 first; the one-block ties (y, w, z) now
  // follow first appearance in the reversed list, A = <u, x, z, w, y>.
  const std::vector<BlockSignature> reversed(blocks.rbegin(), blocks.rend());
  const SequencePlan plan_r = plan_sequence(reversed, {"k"});
  EXPECT_EQ(plan_r.variable_order, (Names{"u", "x", "z", "w", "y"}));
  EXPECT_EQ(names_in_order(plan_r, reversed), (Names{"q1", "p1", "q3", "q2", "p2"}));
}

TEST(PlanSequence, UnresolvedInputsAreReportedAndTreatedAsGiven) {
  const std::vector<BlockSignature> blocks{{"thrust", {"p", "throttle"}, {"F_thrust"}},
                                           {"atmosphere", {"alt"}, {"p"}}};
  const SequencePlan plan = plan_sequence(blocks, {"alt"});
  EXPECT_EQ(plan.unresolved_inputs, (Names{"throttle"}));
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"atmosphere", "thrust"}));
  EXPECT_TRUE(plan.previous_step_values.empty());
}

TEST(PlanSequence, InitiallyKnownNamesNoBlockUsesAreIgnored) {
  const std::vector<BlockSignature> blocks{{"a", {"t"}, {"x"}}};
  const SequencePlan plan = plan_sequence(blocks, {"t", "unused_constant"});
  EXPECT_EQ(plan.variable_order, (Names{"x"}));
}

TEST(PlanSequence, EmptyComputation) {
  const SequencePlan plan = plan_sequence(std::vector<BlockSignature>{}, {"t"});
  EXPECT_TRUE(plan.block_order.empty());
  EXPECT_TRUE(plan.variable_order.empty());
}

// ---------------------------------------------------------------------------------------------
// The paper-like flight graph (figure 1 of the paper, §2.6), with a real loop: control
// compensates the aerodynamic load and sets the incidence that aerodynamics needs.

std::vector<BlockSignature> flight_graph() {
  return {
      {"total", {"F_aero", "F_thrust", "F_control", "g", "m"}, {"accel"}},  // 0
      {"control", {"command", "omega", "F_aero"}, {"F_control", "alpha"}},  // 1
      {"aero", {"mach", "alpha", "q"}, {"F_aero"}},                         // 2
      {"guidance", {"t", "alt", "v_rel"}, {"command"}},                     // 3
      {"dynamic_pressure", {"rho", "v_rel"}, {"q"}},                        // 4
      {"mach_number", {"v_rel", "a"}, {"mach"}},                            // 5
      {"rel_wind", {"v", "wind"}, {"v_rel"}},                               // 6
      {"wind", {"alt"}, {"wind"}},                                          // 7
      {"thrust", {"p"}, {"F_thrust"}},                                      // 8
      {"gravity", {"r"}, {"g"}},                                            // 9
      {"atmosphere", {"alt"}, {"rho", "a", "p"}},                           // 10
      {"geodetic", {"r"}, {"alt"}},                                         // 11
  };
}

const std::set<std::string> k_flight_state{"t", "r", "v", "m", "omega"};

TEST(PlanSequence, FlightGraphVariableOrderFollowsEq38) {
  // Blocks involving each variable: alt 4 (guidance, wind, atmosphere, geodetic), v_rel 4,
  // F_aero 3 (total, control, aero), accel 1, all others 2; ties by first appearance.
  const SequencePlan plan = plan_sequence(flight_graph(), k_flight_state);
  EXPECT_EQ(plan.variable_order,
            (Names{"alt", "v_rel", "F_aero", "F_thrust", "F_control", "g", "command", "alpha",
                   "mach", "q", "rho", "a", "wind", "p", "accel"}));
}

TEST(PlanSequence, FlightGraphOrderIsValidAndItsLoopIsBrokenAtTheEarliestVariableInA) {
  const std::vector<BlockSignature> blocks = flight_graph();
  const SequencePlan plan = plan_sequence(blocks, k_flight_state);
  expect_valid(plan, blocks, k_flight_state);
  // After the open part, control and aero wait for each other (F_aero, alpha); F_aero is
  // earlier in A (rank 2 against 7), so control takes F_aero from the previous step, and total,
  // outside the loop, waits for this step's F_aero.
  EXPECT_EQ(names_in_order(plan, blocks),
            (Names{"geodetic", "gravity", "atmosphere", "thrust", "wind", "rel_wind", "guidance",
                   "mach_number", "dynamic_pressure", "control", "aero", "total"}));
  EXPECT_EQ(plan.previous_step_values, (Names{"F_aero"}));
  EXPECT_EQ(plan.previous_step_reads[1], (Names{"F_aero"}));
  EXPECT_TRUE(plan.previous_step_reads[0].empty()) << "total is outside the loop";
  EXPECT_EQ(plan.loops, (std::vector<Indices>{{1, 2}}));
  EXPECT_TRUE(plan.unresolved_inputs.empty());
}

TEST(PlanSequence, FormatPlanListsBlocksThenTheLists) {
  const std::vector<BlockSignature> blocks{
      {"a", {"y"}, {"x"}}, {"b", {"x", "t"}, {"y"}}, {"c", {"x", "u"}, {}}};
  const SequencePlan plan = plan_sequence(blocks, {"t"});
  EXPECT_EQ(format_plan(plan, blocks),
            "block order (eq. 40):\n"
            "  1. b: x[prev], t -> y\n"
            "  2. a: y -> x\n"
            "  3. c: x, u -> (nothing)\n"
            "variable order A (eq. 38-39): x, y, u\n"
            "previous-step values (need initial values): x\n"
            "unresolved inputs (need values): u\n"
            "loops: {a, b}\n");
}

TEST(PlanSequence, FormatPlanRejectsAPlanForOtherBlocks) {
  const std::vector<BlockSignature> blocks{{"a", {"t"}, {"x"}}, {"b", {"x"}, {"y"}}};
  const SequencePlan plan = plan_sequence(blocks, {"t"});
  EXPECT_THROW(format_plan(plan, std::span(blocks).first(1)), InputError);
}

// ---------------------------------------------------------------------------------------------
// Loops.

TEST(PlanSequence, ThreeBlockLoopIsBrokenOnceAtTheEarliestVariableInA) {
  // x -> y -> z -> x; z is also read by "out", so z is in three blocks and is a_1.
  const std::vector<BlockSignature> blocks{
      {"fx", {"z", "t"}, {"x"}}, {"fy", {"x"}, {"y"}}, {"fz", {"y"}, {"z"}}, {"out", {"z"}, {"w"}}};
  const SequencePlan plan = plan_sequence(blocks, {"t"});
  EXPECT_EQ(plan.variable_order.front(), "z");
  EXPECT_EQ(plan.previous_step_values, (Names{"z"}));
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"fx", "fy", "fz", "out"}));
  EXPECT_EQ(plan.loops, (std::vector<Indices>{{0, 1, 2}}));
  expect_valid(plan, blocks, {"t"});
}

TEST(PlanSequence, BlockReadingItsOwnOutputIsALoopOfOne) {
  const std::vector<BlockSignature> blocks{{"filter", {"u", "y"}, {"y"}}, {"src", {"t"}, {"u"}}};
  const SequencePlan plan = plan_sequence(blocks, {"t"});
  EXPECT_EQ(plan.previous_step_values, (Names{"y"}));
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"src", "filter"}));
  EXPECT_EQ(plan.loops, (std::vector<Indices>{{0}}));
}

TEST(PlanSequence, ReaderOutsideTheLoopWaitsForTheCurrentStepValue) {
  // Loop a <-> b breaks at a_out (in three blocks, ahead of b_out). e also reads a_out and its
  // output e_out is a_1 (four blocks), so e would jump ahead of b and a if the breaker counted
  // as known for every reader; it must wait for a to compute this step's a_out.
  const std::vector<BlockSignature> blocks{{"a", {"b_out"}, {"a_out"}}, {"b", {"a_out"}, {"b_out"}},
                                           {"e", {"a_out"}, {"e_out"}}, {"s1", {"e_out"}, {"x1"}},
                                           {"s2", {"e_out"}, {"x2"}},   {"s3", {"e_out"}, {"x3"}}};
  const SequencePlan plan = plan_sequence(blocks, {});
  EXPECT_EQ(plan.variable_order.front(), "e_out");
  EXPECT_EQ(plan.previous_step_values, (Names{"a_out"}));
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"b", "a", "e", "s1", "s2", "s3"}));
  EXPECT_EQ(plan.previous_step_reads[1], (Names{"a_out"}));
  EXPECT_TRUE(plan.previous_step_reads[2].empty());
}

TEST(PlanSequence, LoopFedByAnotherLoopIsNotBrokenTwice) {
  // Loop 1: a <-> b. Loop 2: c <-> d, and c also reads a. Breaking loop 1 alone cannot help
  // loop 2, and a variable of loop 2 must not be declared while loop 1 still blocks it: each
  // loop gets exactly one breaker, taken from the loop nothing else feeds first.
  const std::vector<BlockSignature> blocks{{"c", {"a_out", "d_out"}, {"c_out"}},
                                           {"d", {"c_out"}, {"d_out"}},
                                           {"a", {"b_out"}, {"a_out"}},
                                           {"b", {"a_out"}, {"b_out"}}};
  const SequencePlan plan = plan_sequence(blocks, {});
  ASSERT_EQ(plan.previous_step_values.size(), 2u);
  // A = <a_out (3 blocks), d_out, c_out, b_out>. Loop 1 breaks at a_out: b takes it from the
  // previous step, while c, outside loop 1, waits for this step's a_out. Loop 2 then breaks at
  // d_out (rank 1 against c_out's 2).
  EXPECT_EQ(plan.previous_step_values, (Names{"a_out", "d_out"}));
  EXPECT_EQ(names_in_order(plan, blocks), (Names{"b", "a", "c", "d"}));
  EXPECT_EQ(plan.previous_step_reads[0], (Names{"d_out"}));
  EXPECT_EQ(plan.loops, (std::vector<Indices>{{0, 1}, {2, 3}}));
  expect_valid(plan, blocks, {});
}

// ---------------------------------------------------------------------------------------------
// Errors.

TEST(PlanSequence, VariableWrittenByTwoBlocksIsAnError) {
  const std::vector<BlockSignature> blocks{{"gravity_j2", {"r"}, {"g"}},
                                           {"gravity_point", {"r"}, {"g"}}};
  try {
    plan_sequence(blocks, {"r"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "gravity_point.writes");
    EXPECT_NE(e.message().find("'g'"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("gravity_j2"), std::string::npos) << e.message();
  }
}

TEST(PlanSequence, BlockWritingAnInitiallyKnownVariableIsAnError) {
  const std::vector<BlockSignature> blocks{{"integrator", {"v"}, {"r"}}};
  EXPECT_THROW(plan_sequence(blocks, {"r", "v"}), InputError);
}

TEST(PlanSequence, RepeatedOrEmptyNamesAreErrors) {
  EXPECT_THROW(
      plan_sequence(std::vector<BlockSignature>{{"a", {"t"}, {"x"}}, {"a", {"t"}, {"y"}}}, {"t"}),
      InputError);
  EXPECT_THROW(plan_sequence(std::vector<BlockSignature>{{"", {"t"}, {"x"}}}, {"t"}), InputError);
  EXPECT_THROW(plan_sequence(std::vector<BlockSignature>{{"a", {""}, {"x"}}}, {"t"}), InputError);
}

// ---------------------------------------------------------------------------------------------
// Properties over random graphs.

constexpr int k_random_graphs = 300;  // enough to meet many shapes; each plan takes microseconds

/// "prefix" followed by n (appending avoids a GCC 12 -Wrestrict false positive on "x" + str).
std::string label(const char* prefix, std::size_t n) {
  std::string s(prefix);
  s += std::to_string(n);
  return s;
}

/// A uniform integer in [0, count).
std::size_t pick(std::mt19937& rng, std::size_t count) {
  return std::uniform_int_distribution<std::size_t>(0, count - 1)(rng);
}

/// A random computation of 1-20 blocks, each writing 1-2 fresh variables and reading 0-4 of:
/// the integrator state s0..s2, inputs nobody writes, and other blocks' outputs. When
/// `acyclic`, a block reads only outputs of blocks earlier in a hidden order, and the blocks
/// are then shuffled so that the input order tells nothing.
std::vector<BlockSignature> random_graph(std::mt19937& rng, bool acyclic) {
  std::vector<BlockSignature> blocks(1 + pick(rng, 20));
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    blocks[b].name = label("b", b);
    const std::size_t n_out = 1 + pick(rng, 2);
    for (std::size_t k = 0; k < n_out; ++k) {
      blocks[b].writes.push_back(label("v", b) + label("_", k));
    }
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::size_t n_in = pick(rng, 5);
    for (std::size_t k = 0; k < n_in; ++k) {
      const std::size_t kind = pick(rng, 10);
      const std::size_t limit = acyclic ? b : blocks.size();
      if (kind == 0) {
        blocks[b].reads.push_back(label("s", pick(rng, 3)));
      } else if (kind == 1) {
        blocks[b].reads.push_back(label("external", b % 2));
      } else if (limit > 0) {
        const std::vector<std::string>& outs = blocks[pick(rng, limit)].writes;
        blocks[b].reads.push_back(outs[pick(rng, outs.size())]);
      }
    }
  }
  std::shuffle(blocks.begin(), blocks.end(), rng);
  return blocks;
}

const std::set<std::string> k_random_state{"s0", "s1", "s2"};

TEST(PlanSequenceProperty, RandomDagsGetATopologicalOrderWithoutPreviousStepValues) {
  std::mt19937 rng(20240611u);
  for (int i = 0; i < k_random_graphs; ++i) {
    const std::vector<BlockSignature> blocks = random_graph(rng, true);
    const SequencePlan plan = plan_sequence(blocks, k_random_state);
    SCOPED_TRACE("graph " + std::to_string(i));
    expect_valid(plan, blocks, k_random_state);
    EXPECT_TRUE(plan.previous_step_values.empty());
    EXPECT_TRUE(plan.loops.empty());
  }
}

TEST(PlanSequenceProperty, RandomGraphsBreakEveryLoopAndOnlyInsideLoops) {
  std::mt19937 rng(19830917u);
  int graphs_with_loops = 0;
  for (int i = 0; i < k_random_graphs; ++i) {
    const std::vector<BlockSignature> blocks = random_graph(rng, false);
    const SequencePlan plan = plan_sequence(blocks, k_random_state);
    SCOPED_TRACE("graph " + std::to_string(i));
    expect_valid(plan, blocks, k_random_state);
    EXPECT_EQ(plan.loops.empty(), plan.previous_step_values.empty());
    EXPECT_LE(plan.loops.size(), plan.previous_step_values.size())
        << "one breaker per loop at least";
    std::map<std::string, std::size_t> writer;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      for (const std::string& w : blocks[b].writes) writer[w] = b;
    }
    std::vector<std::size_t> loop_of(blocks.size(), blocks.size());
    for (std::size_t l = 0; l < plan.loops.size(); ++l) {
      for (const std::size_t b : plan.loops[l]) loop_of[b] = l;
    }
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      for (const std::string& v : plan.previous_step_reads[b]) {
        EXPECT_NE(loop_of[b], blocks.size()) << "a previous-step read outside any loop";
        EXPECT_EQ(loop_of[writer.at(v)], loop_of[b]) << "reader and writer of " << v;
      }
    }
    graphs_with_loops += plan.loops.empty() ? 0 : 1;
  }
  EXPECT_GT(graphs_with_loops, k_random_graphs / 4) << "the generator should make many loops";
}

// ---------------------------------------------------------------------------------------------
// Blocks and Sequence.

/// Writes gain * (sum of its inputs) + bias to its one output.
class Linear final : public Block {
 public:
  Linear(std::string name, std::vector<VarId> inputs, VarId output, double gain, double bias)
      : Block(std::move(name)), output_(declare_write(output)), gain_(gain), bias_(bias) {
    for (const VarId in : inputs) declare_read(in);
  }

 private:
  void do_evaluate(double /*t_s*/, Workspace& ws) const override {
    double sum = 0.0;
    for (const VarId in : reads()) sum += ws.scalar(in);
    ws.scalar(output_) = gain_ * sum + bias_;
  }
  VarId output_;
  double gain_, bias_;
};

TEST(Sequence, RunsBlocksGivenInReverseInDependencyOrder) {
  VariableRegistry reg;
  const VarId x0 = reg.add("x0", 1, "1", "given");
  const VarId x1 = reg.add("x1", 1, "1", "2 x0");
  const VarId x2 = reg.add("x2", 1, "1", "x1 + 1");
  const Linear inc("inc", {x1}, x2, 1.0, 1.0);
  const Linear twice("twice", {x0}, x1, 2.0, 0.0);
  const std::vector<const Block*> blocks{&inc, &twice};
  const Sequence seq(blocks, reg, std::vector<VarId>{x0});
  ASSERT_EQ(seq.blocks().size(), 2u);
  EXPECT_EQ(seq.blocks()[0], &twice);
  Workspace ws(reg);
  ws.scalar(x0) = 3.0;
  seq.run(0.0, ws);
  // Run in input order, inc would read x1 before it is set and give NaN.
  EXPECT_EQ(ws.scalar(x2), 7.0);
}

TEST(Sequence, LoopReadsThePreviousStepValueFromTheWorkspace) {
  VariableRegistry reg;
  const VarId a = reg.add("a", 1, "1", "b + 1");
  const VarId b = reg.add("b", 1, "1", "2 a");
  const Linear fa("fa", {b}, a, 1.0, 1.0);
  const Linear fb("fb", {a}, b, 2.0, 0.0);
  const std::vector<const Block*> blocks{&fa, &fb};
  const Sequence seq(blocks, reg, {});
  // a and b are each in two blocks; b appears first (fa's read), so A = <b, a> and b is the
  // breaker: fa runs on the previous b.
  EXPECT_EQ(seq.plan().previous_step_values, (Names{"b"}));
  Workspace ws(reg);
  ws.scalar(b) = 1.0;  // the initial value the plan asks for
  seq.run(0.0, ws);
  EXPECT_EQ(ws.scalar(a), 2.0);
  EXPECT_EQ(ws.scalar(b), 4.0);
  seq.run(1.0, ws);
  EXPECT_EQ(ws.scalar(a), 5.0);
  EXPECT_EQ(ws.scalar(b), 10.0);
  EXPECT_NE(seq.format().find("fa: b[prev] -> a"), std::string::npos) << seq.format();
}

TEST(Sequence, BlocksForAnOutputAreItsWritersAndTheirsInPlanOrder) {
  // x0 -> twice -> x1 -> inc -> x2, and x0 -> side -> x3: x2 needs twice and inc, not side.
  VariableRegistry reg;
  const VarId x0 = reg.add("x0", 1, "1", "given");
  const VarId x1 = reg.add("x1", 1, "1", "2 x0");
  const VarId x2 = reg.add("x2", 1, "1", "x1 + 1");
  const VarId x3 = reg.add("x3", 1, "1", "x0 - 5");
  const Linear inc("inc", {x1}, x2, 1.0, 1.0);
  const Linear side("side", {x0}, x3, 1.0, -5.0);
  const Linear twice("twice", {x0}, x1, 2.0, 0.0);
  const std::vector<const Block*> blocks{&inc, &side, &twice};
  const Sequence seq(blocks, reg, std::vector<VarId>{x0});
  EXPECT_EQ(seq.blocks_for(std::vector<VarId>{x2}), (std::vector<const Block*>{&twice, &inc}));
  EXPECT_EQ(seq.blocks_for(std::vector<VarId>{x3}), (std::vector<const Block*>{&side}));
  EXPECT_EQ(seq.blocks_for(std::vector<VarId>{x0}).size(), 0u) << "an input needs no block";
  // The subset gives x2 the value run() gives it, and leaves x3 alone.
  Workspace ws(reg);
  ws.scalar(x0) = 3.0;
  ws.scalar(x3) = 99.0;
  for (const Block* b : seq.blocks_for(std::vector<VarId>{x2})) b->evaluate(0.0, ws);
  EXPECT_EQ(ws.scalar(x2), 7.0);
  EXPECT_EQ(ws.scalar(x3), 99.0);
}

TEST(Sequence, BlocksForAnOutputOfAPlanWithALoopAreAllTheBlocks) {
  // A loop reads a value of the previous step that a subset would not refresh.
  VariableRegistry reg;
  const VarId a = reg.add("a", 1, "1", "b + 1");
  const VarId b = reg.add("b", 1, "1", "2 a");
  const VarId c = reg.add("c", 1, "1", "given");
  const VarId d = reg.add("d", 1, "1", "c");
  const Linear fa("fa", {b}, a, 1.0, 1.0);
  const Linear fb("fb", {a}, b, 2.0, 0.0);
  const Linear fd("fd", {c}, d, 1.0, 0.0);
  const std::vector<const Block*> blocks{&fa, &fb, &fd};
  const Sequence seq(blocks, reg, std::vector<VarId>{c});
  ASSERT_FALSE(seq.plan().previous_step_values.empty());
  EXPECT_EQ(seq.blocks_for(std::vector<VarId>{d}).size(), 3u);
}

TEST(Sequence, WorkspaceFromAnotherRegistryIsAnError) {
  VariableRegistry reg;
  const VarId x = reg.add("x", 1, "1", "given");
  const VarId y = reg.add("y", 1, "1", "x");
  const Linear copy("copy", {x}, y, 1.0, 0.0);
  const std::vector<const Block*> blocks{&copy};
  const Sequence seq(blocks, reg, std::vector<VarId>{x});
  VariableRegistry small;
  small.add("x", 1, "1", "given");
  Workspace ws(small);
  EXPECT_THROW(seq.run(0.0, ws), InputError);
  EXPECT_THROW(copy.evaluate(0.0, ws), InputError) << "the block checks the workspace too";
}

TEST(Sequence, NullBlockIsAnError) {
  VariableRegistry reg;
  const std::vector<const Block*> blocks{nullptr};
  EXPECT_THROW(Sequence(blocks, reg, {}), InputError);
}

TEST(Block, RejectsRepeatedDeclarationsAndBadNames) {
  VariableRegistry reg;
  const VarId x = reg.add("x", 1, "1", "given");
  const VarId y = reg.add("y", 1, "1", "x");
  EXPECT_THROW(Linear("twice_read", {x, x}, y, 1.0, 0.0), InputError);
  EXPECT_THROW(Linear("bad name", {x}, y, 1.0, 0.0), InputError);
  EXPECT_THROW(Linear("invalid", {VarId{}}, y, 1.0, 0.0), InputError);
  const Linear ok("ok", {x}, y, 1.0, 0.0);
  EXPECT_EQ(ok.name(), "ok");
  EXPECT_EQ(ok.reads(), std::vector<VarId>{x});
  EXPECT_EQ(ok.writes(), std::vector<VarId>{y});
}

}  // namespace
}  // namespace simspace::flow
