#include "simspace/vehicle/mass_extremes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

namespace simspace::vehicle {
namespace {

/// Principal moments (ascending) of a symmetric tensor.
Vec3 principal_moments(const Mat3& inertia_kg_m2) {
  return Eigen::SelfAdjointEigenSolver<Mat3>(inertia_kg_m2, Eigen::EigenvaluesOnly).eigenvalues();
}

/// How far a tensor is from singular: its least principal moment over its largest (-inf for a
/// zero or non-finite tensor).
double conditioning(const Vec3& principal_kg_m2) {
  if (!principal_kg_m2.allFinite() || !(principal_kg_m2(2) > 0.0)) {
    return -std::numeric_limits<double>::infinity();
  }
  return principal_kg_m2(0) / principal_kg_m2(2);
}

/// The loads searched for tank s: empty and full for the linear model, the breakpoints of the
/// mass table (as propellant left) for a tabulated stage, 0 for a tank detached or without
/// propellant.
std::vector<double> tank_loads(const Vehicle& vehicle, const AttachedSet& attached, std::size_t s) {
  const StageConfig& stage = vehicle.stage(s);
  const double capacity_kg = stage.propellant.mass_kg;
  if (!attached.stage(s) || !(capacity_kg > 0.0)) return {0.0};
  std::vector<double> loads{0.0, capacity_kg};
  if (stage.mass_table) {
    for (double consumed : stage.mass_table->ixx_kg_m2.axes()[0].breakpoints) {
      if (consumed > 0.0 && consumed < capacity_kg) loads.push_back(capacity_kg - consumed);
    }
  }
  return loads;
}

/// A part's own least principal moment and its share of a bound of the largest moment of any
/// assembly holding it, trace(I) + 2 m |c|^2 (the trace of its inertia about the body origin,
/// which bounds the largest moment about any point), each at its worst over the loads.
struct PartBound {
  double least_moment_kg_m2 = 0.0;
  double trace_bound_kg_m2 = 0.0;
};

void add_part(PartBound& sum, const MassProperties& part, double least_moment_kg_m2) {
  sum.least_moment_kg_m2 += least_moment_kg_m2;
  sum.trace_bound_kg_m2 +=
      part.inertia_cg_body_kg_m2.trace() + 2.0 * part.mass_kg * part.cg_body_m.squaredNorm();
}

/// The sums of PartBound over the attached parts. The propellant body's own inertia, f I_full,
/// adds nothing to the least moment (f may be 0); a mass table's stage adds the least over its
/// breakpoints.
PartBound part_bounds(const Vehicle& vehicle, const AttachedSet& attached) {
  PartBound sum;
  for (std::size_t s = 0; s < vehicle.stage_count(); ++s) {
    if (!attached.stage(s)) continue;
    const StageConfig& stage = vehicle.stage(s);
    if (!stage.mass_table) {
      add_part(sum, stage.dry, principal_moments(stage.dry.inertia_cg_body_kg_m2)(0));
      add_part(sum, stage.propellant, 0.0);
      continue;
    }
    double least = std::numeric_limits<double>::infinity();
    PartBound worst;
    for (double left : tank_loads(vehicle, attached, s)) {
      const double consumed = stage.propellant.mass_kg - left;
      const MassProperties p =
          stage_table_at(*stage.mass_table, consumed, stage.dry.mass_kg + left);
      least = std::min(least, principal_moments(p.inertia_cg_body_kg_m2)(0));
      PartBound one;
      add_part(one, p, 0.0);
      worst.trace_bound_kg_m2 = std::max(worst.trace_bound_kg_m2, one.trace_bound_kg_m2);
    }
    sum.least_moment_kg_m2 += least;
    sum.trace_bound_kg_m2 += worst.trace_bound_kg_m2;
  }
  for (std::size_t i = 0; i < vehicle.item_count(); ++i) {
    if (!attached.item(i)) continue;
    const MassProperties& item = vehicle.item(i).mass;
    add_part(sum, item, principal_moments(item.inertia_cg_body_kg_m2)(0));
  }
  return sum;
}

/// Keeps in `out` the load `left_kg` if its tensor is the worst conditioned so far.
void consider(const Vehicle& vehicle, const AttachedSet& attached,
              const std::vector<double>& left_kg, MassExtremes& out, double& worst) {
  const MassProperties p = vehicle.mass_properties(left_kg, attached);
  const Vec3 principal = principal_moments(p.inertia_cg_body_kg_m2);
  const double c = conditioning(principal);
  if (out.left_kg.empty() || c < worst) {
    worst = c;
    out.principal_kg_m2 = principal;
    out.left_kg = left_kg;
  }
}

/// Every combination of the tanks' loads (a mixed-radix count over `loads`).
void search_corners(const Vehicle& vehicle, const AttachedSet& attached,
                    const std::vector<std::vector<double>>& loads, MassExtremes& out) {
  double worst = 0.0;
  std::vector<std::size_t> digit(loads.size(), 0);
  std::vector<double> left(loads.size());
  while (true) {
    for (std::size_t s = 0; s < loads.size(); ++s) left[s] = loads[s][digit[s]];
    consider(vehicle, attached, left, out, worst);
    std::size_t s = 0;
    while (s < loads.size() && ++digit[s] == loads[s].size()) digit[s++] = 0;
    if (s == loads.size()) return;
  }
}

/// Too many corners: the all-full and all-empty loads, and each tank at each of its loads with
/// the others all full, then all empty.
void search_edges(const Vehicle& vehicle, const AttachedSet& attached,
                  const std::vector<std::vector<double>>& loads, MassExtremes& out) {
  double worst = 0.0;
  for (bool full : {true, false}) {
    std::vector<double> base(loads.size());
    for (std::size_t s = 0; s < loads.size(); ++s) base[s] = full ? loads[s].back() : 0.0;
    consider(vehicle, attached, base, out, worst);
    for (std::size_t s = 0; s < loads.size(); ++s) {
      std::vector<double> left = base;
      for (double l : loads[s]) {
        left[s] = l;
        consider(vehicle, attached, left, out, worst);
      }
    }
  }
  out.every_corner = false;
}

}  // namespace

bool is_invertible_inertia(const Vec3& principal_kg_m2, double rel_tol) {
  return principal_kg_m2.allFinite() && principal_kg_m2(2) > 0.0 &&
         principal_kg_m2(0) > rel_tol * principal_kg_m2(2);
}

MassExtremes mass_extremes(const Vehicle& vehicle, const AttachedSet& attached, double rel_tol) {
  MassExtremes out;
  const std::vector<double> empty(vehicle.tank_count(), 0.0);
  out.least_mass_kg = vehicle.mass_properties(empty, attached).mass_kg;
  const PartBound bound = part_bounds(vehicle, attached);
  if (bound.trace_bound_kg_m2 > 0.0 &&
      bound.least_moment_kg_m2 > rel_tol * bound.trace_bound_kg_m2) {
    const std::vector<double> full(vehicle.tank_capacity_kg().begin(),
                                   vehicle.tank_capacity_kg().end());
    out.left_kg = full;
    out.principal_kg_m2 =
        principal_moments(vehicle.mass_properties(full, attached).inertia_cg_body_kg_m2);
    return out;
  }
  std::vector<std::vector<double>> loads;
  std::size_t corners = 1;
  for (std::size_t s = 0; s < vehicle.tank_count(); ++s) {
    loads.push_back(tank_loads(vehicle, attached, s));
    corners = std::min(corners * loads.back().size(), k_max_mass_corners + 1);
  }
  if (corners <= k_max_mass_corners) {
    search_corners(vehicle, attached, loads, out);
  } else {
    search_edges(vehicle, attached, loads, out);
  }
  return out;
}

}  // namespace simspace::vehicle
