#pragma once
/// One function S_j of the per-step computation (paper §2.6): a component that declares, in its
/// constructor, the variables it reads and writes (the Drake style), so that the sequencer can
/// order the blocks before a run (eq. 38-40) and stepping is a flat list of calls.

#include <string>
#include <vector>

#include "simspace/flow/variables.hpp"
#include "simspace/math/types.hpp"

namespace simspace::flow {

class TangentWorkspace;

/// A block of the per-step computation. A derived class calls declare_read/declare_write from
/// its constructor only (the sequence is planned from these declarations once, so declaring
/// later would not be seen) and implements do_evaluate, which must read only what it declared
/// reading and write every variable it declared writing. A block is immutable during a run;
/// everything that changes lives in the Workspace.
class Block {
 public:
  virtual ~Block();
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  /// Unique name of the block, as shown by `simspace plan`.
  const std::string& name() const noexcept { return name_; }
  /// Variables the block reads, in declaration order (its inputs in S_j).
  const std::vector<VarId>& reads() const noexcept { return reads_; }
  /// Variables the block writes, in declaration order (its outputs in S_j).
  const std::vector<VarId>& writes() const noexcept { return writes_; }

  /// Computes the block's outputs at time `t_s` [s] from the values in `ws`. Checks that `ws`
  /// holds every declared variable (InputError otherwise), then calls do_evaluate.
  /// Inline (called once per block per evaluation); the throwing path is out of line.
  void evaluate(double t_s, Workspace& ws) const {
    if (ws.count() < variables_needed_) [[unlikely]]
      throw_small_workspace(ws);
    do_evaluate(t_s, ws);
  }

  /// Whether the block computes its outputs' tangents exactly (do_evaluate_tangent, by
  /// automatic differentiation of templated equations); when not, flow::block_tangent takes
  /// them by central differences of do_evaluate (tangent.hpp).
  virtual bool has_exact_tangent() const noexcept { return false; }
  /// Whether the outputs can depend on the time argument of evaluate or on the discrete
  /// state's instants (ignition times, phase start, start attitude) other than through the
  /// declared reads. When not, the difference tangent skips its time-and-instants directions.
  virtual bool uses_time_or_instants() const noexcept { return true; }
  /// Of a block that uses_time_or_instants: whether its outputs depend on the discrete state's
  /// instants, or on the time argument alone (the earth's rotation angle, a wind that varies
  /// in time). When on the time alone, the difference tangent takes one derivative in t for
  /// every direction instead of one difference per direction.
  virtual bool uses_instants() const noexcept { return true; }
  /// Writes the tangents of the block's outputs from those of its inputs, at time t_s whose
  /// tangent is dt; `ws` holds the nominal values. Only for a block with an exact tangent
  /// (InputError otherwise).
  void evaluate_tangent(double t_s, const RowVecX& dt, const Workspace& ws,
                        TangentWorkspace& tangent) const {
    do_evaluate_tangent(t_s, dt, ws, tangent);
  }

 protected:
  /// A block called `name` (non-empty, no white space; InputError otherwise).
  explicit Block(std::string name);

  /// Declares that the block reads `id`; returns it. InputError when declared twice or invalid.
  VarId declare_read(VarId id);
  /// Declares that the block writes `id`; returns it. InputError when declared twice or invalid.
  VarId declare_write(VarId id);

 private:
  /// The computation itself; called only through evaluate.
  virtual void do_evaluate(double t_s, Workspace& ws) const = 0;
  /// The exact tangent; the default throws InputError (the block has none).
  virtual void do_evaluate_tangent(double t_s, const RowVecX& dt, const Workspace& ws,
                                   TangentWorkspace& tangent) const;

  VarId declare(VarId id, std::vector<VarId>& list, const char* what);
  [[noreturn]] void throw_small_workspace(const Workspace& ws) const;

  std::string name_;
  std::vector<VarId> reads_;
  std::vector<VarId> writes_;
  std::size_t variables_needed_ = 0;  // 1 + the largest declared index: the workspace minimum
};

}  // namespace simspace::flow
