#include "simspace/flow/tangent.hpp"

#include <algorithm>
#include <cmath>
#include <span>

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

/// The fallback of block_tangent: the block's Jacobian by central differences, one read at a
/// time, each moved by `rel` of its own magnitude (or of 1), applied to the reads' tangents;
/// then, per direction, a directional difference in the time and the discrete instants
/// together (the discrete state moved as DiscreteTangent::moved). Reads whose tangent is zero
/// are not moved.
void differences_tangent(const Block& block, double t, const RowVecX& dt, Workspace& ws,
                         TangentWorkspace& tangent, double rel) {
  TangentWorkspace::Scratch& sc = tangent.scratch();
  slot_indices(ws, block.reads(), sc.reads);
  slot_indices(ws, block.writes(), sc.writes);
  const std::vector<std::size_t>& reads = sc.reads;
  const std::vector<std::size_t>& writes = sc.writes;
  std::span<double> v = ws.values();
  MatX& d = tangent.all();
  const Eigen::Index m = d.cols();
  std::vector<double>& write0 = sc.write0;
  std::vector<double>& plus = sc.plus;
  write0.resize(writes.size());
  plus.resize(writes.size());
  for (std::size_t i = 0; i < writes.size(); ++i) write0[i] = v[writes[i]];
  MatX& out = sc.out;
  out.setZero(static_cast<Eigen::Index>(writes.size()), m);
  const DiscreteState* original_ds = nullptr;  // set while a moved discrete state is in ws
  // Adds J_k (the outputs' slope in one input, `move` setting it to nominal + h) times `row`.
  auto add_column = [&](const auto& move, double h, const RowVecX& row) {
    move(h);
    block.evaluate(t, ws);
    for (std::size_t i = 0; i < writes.size(); ++i) plus[i] = v[writes[i]];
    move(-h);
    block.evaluate(t, ws);
    for (std::size_t i = 0; i < writes.size(); ++i) {
      const double slope = (plus[i] - v[writes[i]]) / (2.0 * h);
      if (std::isfinite(slope)) out.row(static_cast<Eigen::Index>(i)) += slope * row;
    }
    move(0.0);
  };
  try {
    for (std::size_t k : reads) {
      const double v0 = v[k];
      const RowVecX row = d.row(static_cast<Eigen::Index>(k));
      if (!std::isfinite(v0) || row.isZero(0.0)) continue;
      add_column([&](double h) { v[k] = v0 + h; }, rel * std::max(std::abs(v0), 1.0), row);
    }
    const DiscreteTangent& dd = tangent.discrete();
    const double t0 = t;
    for (Eigen::Index j = 0; j < m && block.uses_time_or_instants(); ++j) {
      if (dt[j] == 0.0 && dd.fixed(j)) continue;
      const double h = dd.step(t0, dt[j], j, rel);
      const RowVecX unit = RowVecX::Unit(m, j);
      if (dd.fixed(j)) {
        add_column([&](double hh) { t = t0 + hh * dt[j]; }, h, unit);
        continue;
      }
      original_ds = &ws.discrete();
      const DiscreteState plus_ds = dd.moved(*original_ds, j, h);
      const DiscreteState minus_ds = dd.moved(*original_ds, j, -h);
      add_column(
          [&](double hh) {
            t = t0 + hh * dt[j];
            ws.set_discrete(hh > 0.0 ? plus_ds : hh < 0.0 ? minus_ds : *original_ds);
          },
          h, unit);
      original_ds = nullptr;
    }
  } catch (...) {
    for (std::size_t i = 0; i < writes.size(); ++i) v[writes[i]] = write0[i];
    if (original_ds != nullptr) ws.set_discrete(*original_ds);
    throw;
  }
  for (std::size_t i = 0; i < writes.size(); ++i) {
    v[writes[i]] = write0[i];
    const Eigen::Index w = static_cast<Eigen::Index>(writes[i]);
    d.row(w) = std::isfinite(write0[i]) ? RowVecX(out.row(static_cast<Eigen::Index>(i)))
                                        : RowVecX::Zero(m);
  }
}

}  // namespace

void block_tangent(const Block& block, double t, const RowVecX& dt, Workspace& ws,
                   TangentWorkspace& tangent, const TangentOptions& options) {
  if (dt.size() != tangent.directions()) {
    throw InputError(block.name(), "the time's tangent has " + std::to_string(dt.size()) +
                                       " directions, the workspace's " +
                                       std::to_string(tangent.directions()));
  }
  if (options.exact_blocks && block.has_exact_tangent() &&
      tangent.directions() <= k_max_exact_directions) {
    block.evaluate_tangent(t, dt, ws, tangent);
    return;
  }
  differences_tangent(block, t, dt, ws, tangent, options.relative_step);
}

void run_tangent(const Sequence& sequence, double t, const RowVecX& dt, Workspace& ws,
                 TangentWorkspace& tangent, const TangentOptions& options) {
  for (const Block* block : sequence.blocks()) block_tangent(*block, t, dt, ws, tangent, options);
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
