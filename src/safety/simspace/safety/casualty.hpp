#pragma once
/// Expected casualties E_c of a flight in the simple form of a flight safety analysis
/// (docs/range-safety.md, "Casualty expectation"): for each piece of debris that comes down,
///
///   E_c = A_c  integral of rho(x) N(x; x_impact, Sigma) dx,
///
/// the debris' casualty area A_c [m^2] times the population density rho [people/m^2] averaged
/// over the normal dispersion of its impact point (standard deviations sigma_along along the
/// impact's ground track and sigma_cross across it). The casualty area of a fragment of
/// projected area A is A_c = (sqrt(A_person) + sqrt(A))^2 with A_person = 0.36 m^2, the
/// standing person of NASA-STD-8719.14 (debris casualty area, its 0.6 m = sqrt(0.36 m^2)
/// term). The integral is an equal-probability product rule in the along/cross axes: 32 strata
/// of equal probability per axis, each sampled at its median (the normal quantile of
/// (k + 1/2) / 32), all 1,024 nodes of weight 1/1,024. Unlike a Gauss rule it does not
/// assume a smooth density: for the cells of a grid, piecewise constant, its error is that of
/// counting strata (a straight edge through the centre is split exactly in half; an edge at
/// distance x from it is placed to within one stratum, ~0.04 sigma near the centre). The
/// collective risk limit of 14 CFR 450.101(a)(1), E_c <= 1e-4 for
/// the public, is the threshold reported.
///
/// A failure in flight: at each sample of the IIP trace, the vehicle's debris (casualty area
/// A_c,failure) would land about the IIP; E_c(t) is that conditional expectation, and the
/// flight's failure contribution is sum_i P_f (dt_i / T) E_c(t_i), a failure probability P_f
/// spread evenly over the T seconds of the trace (dt_i the time each sample stands for).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "simspace/safety/geo_polygon.hpp"
#include "simspace/safety/zones.hpp"

namespace simspace::safety {

/// The projected area of a standing person [m^2] (NASA-STD-8719.14).
inline constexpr double k_person_area_m2 = 0.36;
/// The collective risk limit for the public [casualties per flight] (14 CFR 450.101(a)(1)).
inline constexpr double k_collective_risk_limit = 1.0e-4;

/// Casualty area [m^2] of a fragment of projected area `debris_area_m2` [m^2]:
/// (sqrt(k_person_area_m2) + sqrt(A))^2.
double casualty_area_m2(double debris_area_m2);

/// One point of a population grid as read: a cell's centre and its density.
struct PopulationPoint {
  GeoPoint centre;
  double people_per_m2 = 0.0;
};

/// What is wrong with a list of population points: the point's index (or the number of points
/// when the fault is a missing cell) and why.
struct PopulationFault {
  std::size_t point = 0;
  std::string message;
};

/// A regular latitude-longitude grid of population density: cell centres lat0 + i dlat,
/// lon0 + j dlon, each cell of constant density. Outside the grid the density is 0.
class PopulationGrid {
 public:
  /// The grid of `points` (in any order), which must fill a regular grid: every combination
  /// of their distinct latitudes and longitudes present exactly once, the latitudes (and the
  /// longitudes) evenly spaced, at least one of each, densities finite and >= 0. Throws
  /// InputError naming the point ("[i]") otherwise (see check).
  explicit PopulationGrid(const std::vector<PopulationPoint>& points);

  /// The first fault of `points`, if any: a negative or non-finite density, a duplicate cell,
  /// uneven spacing, a missing cell (a hole, named by its latitude and longitude).
  static std::optional<PopulationFault> check(const std::vector<PopulationPoint>& points);

  /// The density [people/m^2] at `p`: that of the cell containing it, 0 outside the grid.
  double density_at(const GeoPoint& p) const;
  /// Whether `p` falls inside the grid's cells.
  bool covers(const GeoPoint& p) const;
  /// Whether every point within `radius_m` of `p` (great-circle, on R1) lies outside the grid:
  /// a quick bound on latitude and longitude, conservative near the poles.
  bool far_from(const GeoPoint& p, double radius_m) const;

 private:
  /// The index (i * n_lon_ + j) of the cell containing `p`, none outside the grid.
  std::optional<std::size_t> cell_of(const GeoPoint& p) const;

  double lat0_rad_ = 0.0, dlat_rad_ = 0.0, lon0_rad_ = 0.0, dlon_rad_ = 0.0;
  std::size_t n_lat_ = 0, n_lon_ = 0;
  std::vector<double> density_;  ///< [i * n_lon_ + j]
};

/// The dispersion of an impact point: standard deviations along and across a bearing.
struct ImpactDispersion {
  double sigma_along_m = 0.0;
  double sigma_cross_m = 0.0;
  double bearing_rad = 0.0;  ///< the along axis, clockwise from north
};

/// The mean population density [people/m^2] over the normal dispersion `d` about `centre`.
double mean_density_per_m2(const PopulationGrid& grid, const GeoPoint& centre,
                           const ImpactDispersion& d);

/// A part that comes down, as the casualty estimate needs it.
struct DebrisImpact {
  std::string part;
  GeoPoint point;
  double casualty_area_m2 = 0.0;
  ImpactDispersion dispersion;
};

/// A failure in flight, as the casualty estimate needs it.
struct FailureModel {
  double probability = 0.0;        ///< P_f over the flight [-]
  double casualty_area_m2 = 0.0;   ///< A_c,failure of the vehicle's debris
  double sigma_m = 0.0;            ///< the dispersion about the IIP, both axes
};

/// The expected casualties of a flight.
struct CasualtyReport {
  struct Part {
    std::string part;
    double casualty_area_m2 = 0.0;
    double density_per_m2 = 0.0;  ///< the mean density over its dispersion
    double expected = 0.0;        ///< E_c
    bool covered = true;          ///< its impact fell inside the population grid
  };
  std::vector<Part> parts;
  std::vector<double> failure_conditional;  ///< E_c(t_i) per trace sample, 0 without an IIP
  double failure_expected = 0.0;            ///< sum_i P_f (dt_i / T) E_c(t_i)
  double total = 0.0;                       ///< the parts' E_c plus failure_expected
  double limit = k_collective_risk_limit;
  bool within_limit() const { return total <= limit; }
};

/// E_c of every part in `impacts` and, when `failure` is given, of a failure along `trace`.
CasualtyReport expected_casualties(const PopulationGrid& grid,
                                   std::span<const DebrisImpact> impacts,
                                   std::span<const TraceSample> trace,
                                   const std::optional<FailureModel>& failure);

}  // namespace simspace::safety
