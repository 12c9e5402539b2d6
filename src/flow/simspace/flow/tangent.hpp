#pragma once
/// Tangents of the per-step computation (paper §2.6) along m directions: the derivative of
/// every workspace variable with respect to m parameters, propagated through the blocks in
/// plan order. This is the right-hand side's f_t dt + f_x dx that forward sensitivities
/// (ode/sensitivity.hpp) integrate.
///
/// A block gives its outputs' tangents from its inputs' tangents in one of two ways:
/// - exactly: a block whose equations are templates on the scalar type implements
///   do_evaluate_tangent with automatic differentiation (the helpers below read its inputs as
///   AutoDiff values seeded with their tangents and write the outputs' derivatives);
/// - by central differences of its own do_evaluate (block_tangent), the fallback for blocks
///   not yet templated: the block's Jacobian, one declared read at a time (each moved by a
///   relative step of its own magnitude, so that reads of very different sizes and tangents
///   are all differenced well), applied to the reads' tangents. It costs two evaluations of
///   that one block per read whose tangent is not zero (and two for the time), whatever m.
/// A variable whose value is NaN where it is undefined (the Mach number in vacuum) has a zero
/// tangent there, and so has a finite value whose derivative is not (a kink: the total
/// incidence atan2(|(v, w)|, u) at zero incidence), the symmetric difference's value.

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <optional>
#include <vector>

#include "simspace/flow/block.hpp"
#include "simspace/flow/discrete_state.hpp"
#include "simspace/flow/sequencer.hpp"
#include "simspace/flow/variables.hpp"
#include "simspace/math/types.hpp"

namespace simspace::flow {

/// The most directions the exact block tangents carry; with more, every block is differenced.
inline constexpr int k_max_exact_directions = 32;

/// The automatic-differentiation scalar of the exact block tangents: its derivatives are
/// stored inline (at most k_max_exact_directions), so that no operation allocates.
using AutoDiff = Eigen::AutoDiffScalar<
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, k_max_exact_directions, 1>>;

/// The derivatives along the m directions of the discrete state's instants, which move with p
/// when the events that set them do: the phase's start time, each motor's ignition time and
/// the attitude at the phase start (column-major, 9 rows).
struct DiscreteTangent {
  RowVecX phase_start;  ///< 1 x m
  MatX ignitions;       ///< motors x m
  MatX attitude;        ///< 9 x m
  /// Zero tangents for `motors` motors and m directions.
  static DiscreteTangent zero(std::size_t motors, int m);
  /// Whether column j is zero (no instant moves along it).
  bool fixed(Eigen::Index j) const;
  /// The discrete state `ds` with its instants moved by h times column j.
  DiscreteState moved(const DiscreteState& ds, Eigen::Index j, double h) const;
  /// The step h of a central difference along column j of the instants (and of a time
  /// moving by dt_j with them) whose largest move is `rel` of |t| (or of 1 s; of 1 for the
  /// attitude's entries). 0 when nothing moves.
  double step(double t, double dt_j, Eigen::Index j, double rel) const;
};

/// For every slot of a workspace layout, its derivatives along m directions: row k of the
/// matrix is d(slot k)/dp (1 x m).
class TangentWorkspace {
 public:
  /// Zero tangents for the layout of `registry`, m directions (m >= 1).
  TangentWorkspace(const VariableRegistry& registry, int m);

  int directions() const noexcept { return static_cast<int>(d_.cols()); }
  /// The size(id) x m rows of variable `id`.
  Eigen::Block<MatX> of(VarId id) { return d_.middleRows(offset(id), size(id)); }
  Eigen::Block<const MatX> of(VarId id) const { return d_.middleRows(offset(id), size(id)); }
  /// Every row, in the workspace's layout.
  MatX& all() noexcept { return d_; }
  const MatX& all() const noexcept { return d_; }
  /// The tangents of the discrete state's instants (zero unless set).
  DiscreteTangent& discrete() noexcept { return discrete_; }
  const DiscreteTangent& discrete() const noexcept { return discrete_; }

 private:
  Eigen::Index offset(VarId id) const { return static_cast<Eigen::Index>(slots_.at(id.index).first); }
  Eigen::Index size(VarId id) const { return static_cast<Eigen::Index>(slots_.at(id.index).second); }

  std::vector<std::pair<std::size_t, std::size_t>> slots_;  // (offset, size) per variable
  MatX d_;
  DiscreteTangent discrete_;

 public:
  /// The discrete state with its instants moved along one direction, both ways, for the
  /// fallback's difference in the time and the instants (DiscreteTangent::moved).
  struct InstantMove {
    double h = 0.0;  ///< the step (DiscreteTangent::step); 0: nothing moves along j
    bool fixed = true;  ///< no instant moves along j (only the time, by dt_j)
    std::optional<DiscreteState> plus, minus;  ///< set when not fixed
  };
  /// Buffers of the difference fallback, reused from block to block (no allocation once
  /// grown). The instants' moves are made once per evaluation of a sequence, for every block.
  struct Scratch {
    std::vector<std::size_t> reads, writes, active;
    std::vector<double> write0, plus, jacobian, read_tangents, out;
    std::vector<InstantMove> moves;
    bool moves_made = false;
  };
  Scratch& scratch() noexcept { return scratch_; }

 private:
  Scratch scratch_;
};

/// How block_tangent and run_tangent take the tangents.
struct TangentOptions {
  /// Use the blocks' exact tangents where they have them (false: differences for every block,
  /// to check the exact ones against).
  bool exact_blocks = true;
  /// Relative size of the fallback's central-difference move of a read: this fraction of its
  /// magnitude, or of 1 for a magnitude below 1 (the time: of |t|, or of 1 s).
  double relative_step = 1e-6;
};

/// The tangents of the variables `block` writes, from the tangents of those it reads, at
/// time t whose tangent is dt (1 x m). `ws` holds the nominal values (the block's outputs at
/// them); it is moved and restored by the difference fallback, so it must be writable.
void block_tangent(const Block& block, double t, const RowVecX& dt, Workspace& ws,
                   TangentWorkspace& tangent, const TangentOptions& options = {});

/// block_tangent of every block of `sequence` in plan order: after it, `tangent` holds the
/// derivative of every variable the sequence computes. The tangents of the sequence's inputs
/// (the state, t_phase) must be set before; `ws` must hold the nominal evaluation at t.
void run_tangent(const Sequence& sequence, double t, const RowVecX& dt, Workspace& ws,
                 TangentWorkspace& tangent, const TangentOptions& options = {});

// ---- helpers of exact block tangents ---------------------------------------------------

/// The scalar `id` as an AutoDiff value carrying its tangent.
AutoDiff ad_scalar(const Workspace& ws, const TangentWorkspace& tangent, VarId id);
/// The 3-vector `id` as AutoDiff values.
Vec3T<AutoDiff> ad_vec3(const Workspace& ws, const TangentWorkspace& tangent, VarId id);
/// The 3x3 matrix `id` (column-major, as Mat3 is stored) as AutoDiff values.
Mat3T<AutoDiff> ad_mat3(const Workspace& ws, const TangentWorkspace& tangent, VarId id);
/// Writes the derivatives of `value` as the tangent of scalar `id`.
void put_tangent(TangentWorkspace& tangent, VarId id, const AutoDiff& value);
/// Writes the derivatives of the 3 (or 9, column-major) values as the tangent of `id`.
void put_tangent(TangentWorkspace& tangent, VarId id, const Vec3T<AutoDiff>& value);
void put_tangent(TangentWorkspace& tangent, VarId id, const Mat3T<AutoDiff>& value);

}  // namespace simspace::flow
