#include "simspace/flow/tangent.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace::flow {

DiscreteTangent DiscreteTangent::zero(std::size_t motors, int m) {
  return DiscreteTangent{RowVecX::Zero(m), MatX::Zero(static_cast<Eigen::Index>(motors), m),
                         MatX::Zero(9, m)};
}

bool DiscreteTangent::fixed(Eigen::Index j) const {
  return phase_start[j] == 0.0 && ignitions.col(j).isZero(0.0) && attitude.col(j).isZero(0.0);
}

DiscreteState DiscreteTangent::moved(const DiscreteState& ds, Eigen::Index j, double h) const {
  std::vector<double> shifts(static_cast<std::size_t>(ignitions.rows()));
  for (Eigen::Index i = 0; i < ignitions.rows(); ++i) {
    shifts[static_cast<std::size_t>(i)] = h * ignitions(i, j);
  }
  const Mat3 attitude_shift = h * Eigen::Map<const Mat3>(VecX(attitude.col(j)).data());
  return ds.moved(h * phase_start[j], shifts, attitude_shift);
}

double DiscreteTangent::step(double t, double dt_j, Eigen::Index j, double rel) const {
  double s = std::max(std::abs(dt_j), std::abs(phase_start[j]));
  if (ignitions.rows() > 0) s = std::max(s, ignitions.col(j).cwiseAbs().maxCoeff());
  s /= std::max(std::abs(t), 1.0);
  s = std::max(s, attitude.col(j).cwiseAbs().maxCoeff());
  return s > 0.0 ? rel / s : 0.0;
}

TangentWorkspace::TangentWorkspace(const VariableRegistry& registry, int m) {
  if (m < 1) throw InputError("directions", "expected at least one direction");
  for (const VariableInfo& info : registry) slots_.emplace_back(info.offset, info.size);
  d_ = MatX::Zero(static_cast<Eigen::Index>(registry.total_size()), m);
  discrete_ = DiscreteTangent::zero(0, m);
}

namespace {

/// The slots of `ids` in `ws` into `out`: their offsets in the array, one per double.
void slot_indices(const Workspace& ws, const std::vector<VarId>& ids,
                  std::vector<std::size_t>& out) {
  out.clear();
  const double* base = ws.values().data();
  for (VarId id : ids) {
    const std::span<const double> v = ws.view(id);
    for (std::size_t k = 0; k < v.size(); ++k) {
      out.push_back(static_cast<std::size_t>(v.data() - base) + k);
    }
  }
}

/// The moves of the discrete state's instants along each direction with its time (see
/// DiscreteTangent::step), made once per evaluation of a sequence: every block that uses the
/// time or the instants is differenced along the same moves.
void make_instant_moves(double t, const RowVecX& dt, const Workspace& ws,
                        TangentWorkspace& tangent, double rel) {
  TangentWorkspace::Scratch& sc = tangent.scratch();
  const DiscreteTangent& dd = tangent.discrete();
  const Eigen::Index m = dt.size();
  sc.moves.resize(static_cast<std::size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j) {
    TangentWorkspace::InstantMove& move = sc.moves[static_cast<std::size_t>(j)];
    move.fixed = dd.fixed(j);
    move.h = dt[j] == 0.0 && move.fixed ? 0.0 : dd.step(t, dt[j], j, rel);
    if (move.h == 0.0 || move.fixed) continue;
    move.plus = dd.moved(ws.discrete(), j, move.h);
    move.minus = dd.moved(ws.discrete(), j, -move.h);
  }
  sc.moves_made = true;
}

/// The central difference of the block's outputs (`writes`) in one input: `move(h)` sets it
/// to nominal + h. Writes the slope into `slope` (0 where it is not finite).
template <class Move>
void central_slope(const Block& block, double& t, Workspace& ws, const Move& move, double h,
                   TangentWorkspace::Scratch& sc, double* slope) {
  std::span<double> v = ws.values();
  const std::vector<std::size_t>& writes = sc.writes;
  move(h);
  block.evaluate(t, ws);
  for (std::size_t i = 0; i < writes.size(); ++i) sc.plus[i] = v[writes[i]];
  move(-h);
  block.evaluate(t, ws);
  for (std::size_t i = 0; i < writes.size(); ++i) {
    const double s = (sc.plus[i] - v[writes[i]]) / (2.0 * h);
    slope[i] = std::isfinite(s) ? s : 0.0;
  }
  move(0.0);
}

/// The block's Jacobian in its reads (those whose value is finite and whose tangent is not
/// zero), one read at a time, each moved by `rel` of its own magnitude (or of 1), applied to
/// the reads' tangents in one product: out (writes x m) = J (writes x active) R (active x m).
void add_read_columns(const Block& block, double t, Workspace& ws, const TangentWorkspace& tangent,
                      TangentWorkspace::Scratch& sc, double rel) {
  std::span<double> v = ws.values();
  const MatX& d = tangent.all();
  const Eigen::Index m = d.cols();
  sc.active.clear();
  for (std::size_t k : sc.reads) {
    if (std::isfinite(v[k]) && !d.row(static_cast<Eigen::Index>(k)).isZero(0.0)) {
      sc.active.push_back(k);
    }
  }
  const auto n_w = static_cast<Eigen::Index>(sc.writes.size());
  const auto n_a = static_cast<Eigen::Index>(sc.active.size());
  if (n_a == 0) return;
  sc.jacobian.resize(static_cast<std::size_t>(n_w * n_a));
  sc.read_tangents.resize(static_cast<std::size_t>(n_a * m));
  Eigen::Map<MatX> jac(sc.jacobian.data(), n_w, n_a);
  Eigen::Map<MatX> r(sc.read_tangents.data(), n_a, m);
  for (Eigen::Index a = 0; a < n_a; ++a) {
    const std::size_t k = sc.active[static_cast<std::size_t>(a)];
    const double v0 = v[k];
    const auto move = [&](double h) { v[k] = v0 + h; };
    central_slope(block, t, ws, move, rel * std::max(std::abs(v0), 1.0), sc, jac.col(a).data());
    r.row(a) = d.row(static_cast<Eigen::Index>(k));
  }
  Eigen::Map<MatX>(sc.out.data(), n_w, m).noalias() += jac.lazyProduct(r);  // small: no GEMM
}

/// Per direction j, the directional difference in the time (by dt_j) and the discrete
/// instants together (the moves of make_instant_moves), added to column j of out.
void add_instant_columns(const Block& block, double t0, Workspace& ws,
                         const RowVecX& dt, TangentWorkspace::Scratch& sc,
                         const DiscreteState*& original_ds) {
  const Eigen::Index m = dt.size();
  Eigen::Map<MatX> out(sc.out.data(), static_cast<Eigen::Index>(sc.writes.size()), m);
  double t = t0;
  sc.jacobian.resize(sc.writes.size());
  double* slope = sc.jacobian.data();
  for (Eigen::Index j = 0; j < m; ++j) {
    const TangentWorkspace::InstantMove& mv = sc.moves[static_cast<std::size_t>(j)];
    if (mv.h == 0.0) continue;
    if (mv.fixed) {
      central_slope(block, t, ws, [&](double hh) { t = t0 + hh * dt[j]; }, mv.h, sc, slope);
    } else {
      original_ds = &ws.discrete();
      const DiscreteState* nominal = original_ds;
      const auto move = [&](double hh) {
        t = t0 + hh * dt[j];
        ws.set_discrete(hh > 0.0 ? *mv.plus : hh < 0.0 ? *mv.minus : *nominal);
      };
      central_slope(block, t, ws, move, mv.h, sc, slope);
      original_ds = nullptr;
    }
    out.col(j) += Eigen::Map<const VecX>(slope, out.rows());
  }
}

/// For a block whose outputs depend on the time but on no instant: the central difference in
/// t (moved by `rel` of |t|, or of 1 s) times each direction's dt, added to out.
void add_time_column(const Block& block, double t0, Workspace& ws, const RowVecX& dt,
                     TangentWorkspace::Scratch& sc, double rel) {
  if (dt.isZero(0.0)) return;
  const Eigen::Index m = dt.size();
  Eigen::Map<MatX> out(sc.out.data(), static_cast<Eigen::Index>(sc.writes.size()), m);
  sc.jacobian.resize(sc.writes.size());
  double t = t0;
  central_slope(block, t, ws, [&](double h) { t = t0 + h; }, rel * std::max(std::abs(t0), 1.0),
                sc, sc.jacobian.data());
  out.noalias() += Eigen::Map<const VecX>(sc.jacobian.data(), out.rows()) * dt;
}

/// The fallback of block_tangent: the Jacobian in the reads (add_read_columns) and, for a
/// block that uses them, the differences in the time and the instants (add_instant_columns;
/// add_time_column for a block that uses the time alone), applied to their tangents. Restores
/// the workspace's outputs and discrete state, also when the block throws.
void differences_tangent(const Block& block, double t, const RowVecX& dt, Workspace& ws,
                         TangentWorkspace& tangent, double rel) {
  TangentWorkspace::Scratch& sc = tangent.scratch();
  slot_indices(ws, block.reads(), sc.reads);
  slot_indices(ws, block.writes(), sc.writes);
  std::span<double> v = ws.values();
  MatX& d = tangent.all();
  const Eigen::Index m = d.cols();
  const std::size_t n_w = sc.writes.size();
  sc.write0.resize(n_w);
  sc.plus.resize(n_w);
  for (std::size_t i = 0; i < n_w; ++i) sc.write0[i] = v[sc.writes[i]];
  sc.out.assign(n_w * static_cast<std::size_t>(m), 0.0);
  const DiscreteState* original_ds = nullptr;  // set while a moved discrete state is in ws
  try {
    add_read_columns(block, t, ws, tangent, sc, rel);
    if (block.uses_time_or_instants() && !block.uses_instants()) {
      add_time_column(block, t, ws, dt, sc, rel);
    } else if (block.uses_time_or_instants()) {
      if (!sc.moves_made) make_instant_moves(t, dt, ws, tangent, rel);
      add_instant_columns(block, t, ws, dt, sc, original_ds);
    }
  } catch (...) {
    for (std::size_t i = 0; i < n_w; ++i) v[sc.writes[i]] = sc.write0[i];
    if (original_ds != nullptr) ws.set_discrete(*original_ds);
    throw;
  }
  const Eigen::Map<const MatX> out(sc.out.data(), static_cast<Eigen::Index>(n_w), m);
  for (std::size_t i = 0; i < n_w; ++i) {
    v[sc.writes[i]] = sc.write0[i];
    const auto w = static_cast<Eigen::Index>(sc.writes[i]);
    if (std::isfinite(sc.write0[i])) {
      d.row(w) = out.row(static_cast<Eigen::Index>(i));
    } else {
      d.row(w).setZero();
    }
  }
}

/// Checks that dt has the workspace's directions (InputError at `where` otherwise) and starts
/// an evaluation: the instants' moves are made again for it.
void begin_tangent(const std::string& where, const RowVecX& dt, TangentWorkspace& tangent) {
  if (dt.size() != tangent.directions()) {
    throw InputError(where, "the time's tangent has " + std::to_string(dt.size()) +
                                " directions, the workspace's " +
                                std::to_string(tangent.directions()));
  }
  tangent.scratch().moves_made = false;
}

/// block_tangent without the argument checks, with the instants' moves of the current
/// sequence evaluation (Scratch::moves_made).
void one_block_tangent(const Block& block, double t, const RowVecX& dt, Workspace& ws,
                       TangentWorkspace& tangent, const TangentOptions& options) {
  if (options.exact_blocks && block.has_exact_tangent() &&
      tangent.directions() <= k_max_exact_directions) {
    block.evaluate_tangent(t, dt, ws, tangent);
    return;
  }
  differences_tangent(block, t, dt, ws, tangent, options.relative_step);
}

}  // namespace

void block_tangent(const Block& block, double t, const RowVecX& dt, Workspace& ws,
                   TangentWorkspace& tangent, const TangentOptions& options) {
  begin_tangent(block.name(), dt, tangent);
  one_block_tangent(block, t, dt, ws, tangent, options);
}

void run_tangent(const Sequence& sequence, double t, const RowVecX& dt, Workspace& ws,
                 TangentWorkspace& tangent, const TangentOptions& options) {
  begin_tangent("tangent", dt, tangent);
  for (const Block* block : sequence.blocks()) one_block_tangent(*block, t, dt, ws, tangent, options);
}

// ---- helpers of exact block tangents ---------------------------------------------------

namespace {

AutoDiff seeded(double value, const Eigen::Ref<const RowVecX>& row) {
  AutoDiff::DerType d = row.transpose();
  if (!std::isfinite(value)) d.setZero();
  return AutoDiff(value, d);
}

/// The derivative row of `value`: zero for a constant, where the value is undefined, and
/// where the derivative is (a finite value at a kink, such as the total incidence
/// atan2(|(v, w)|, u) at zero incidence: the symmetric difference's 0, as the fallback gives).
RowVecX derivative_row(const AutoDiff& value, Eigen::Index m) {
  if (value.derivatives().size() == 0 || !std::isfinite(value.value())) return RowVecX::Zero(m);
  RowVecX row = value.derivatives().transpose();
  for (Eigen::Index j = 0; j < row.size(); ++j) {
    if (!std::isfinite(row[j])) row[j] = 0.0;
  }
  return row;
}

}  // namespace

AutoDiff ad_scalar(const Workspace& ws, const TangentWorkspace& tangent, VarId id) {
  return seeded(ws.scalar(id), tangent.of(id).row(0));
}

Vec3T<AutoDiff> ad_vec3(const Workspace& ws, const TangentWorkspace& tangent, VarId id) {
  const std::span<const double> v = ws.view(id);
  const auto rows = tangent.of(id);
  Vec3T<AutoDiff> out;
  for (int i = 0; i < 3; ++i) out[i] = seeded(v[i], rows.row(i));
  return out;
}

Mat3T<AutoDiff> ad_mat3(const Workspace& ws, const TangentWorkspace& tangent, VarId id) {
  const std::span<const double> v = ws.view(id);
  const auto rows = tangent.of(id);
  Mat3T<AutoDiff> out;
  for (int k = 0; k < 9; ++k) out(k % 3, k / 3) = seeded(v[k], rows.row(k));
  return out;
}

void put_tangent(TangentWorkspace& tangent, VarId id, const AutoDiff& value) {
  tangent.of(id).row(0) = derivative_row(value, tangent.directions());
}

void put_tangent(TangentWorkspace& tangent, VarId id, const Vec3T<AutoDiff>& value) {
  auto rows = tangent.of(id);
  for (int i = 0; i < 3; ++i) rows.row(i) = derivative_row(value[i], tangent.directions());
}

void put_tangent(TangentWorkspace& tangent, VarId id, const Mat3T<AutoDiff>& value) {
  auto rows = tangent.of(id);
  for (int k = 0; k < 9; ++k) {
    rows.row(k) = derivative_row(value(k % 3, k / 3), tangent.directions());
  }
}

}  // namespace simspace::flow
