#pragma once
/// Jettisoned parts flown ballistically from separation to the ground, and the interface the
/// range-safety checks (zones, drop zones, casualty expectation) build on
/// (docs/range-safety.md, "Jettisoned parts").
///
/// A part is every stage and item a phase's `jettison:` list drops. It starts from the
/// vehicle's state at the start of that phase (the run's PhaseCheckpoint: ECI position and
/// inertial velocity, before the jettison) as a point mass of its own mass (a stage: dry mass
/// plus the propellant left in its tank; an item: its mass) with its `debris:` drag
/// (DebrisDrag), in the mission's gravity, atmosphere and wind over the rotating earth.
///
/// Footprint: the part is flown four more times, with C_D x 0.8 and x 1.2 and with the
/// separation velocity changed by -1 and +1 m/s along the cross-track direction (unit vector
/// of r x v_rel, normal to the earth-relative velocity and to the radius). Each impact's
/// offset from the nominal one, on the local horizontal plane at the nominal impact, is
/// projected on the along-range direction (the horizontal direction from the separation point
/// to the nominal impact; for a part dropped at rest that of its impact velocity, else north)
/// and on the cross-range direction (up x along); the half-widths are the largest absolute
/// projections.

#include <string>
#include <vector>

#include "simspace/safety/ballistic_flight.hpp"
#include "simspace/safety/debris.hpp"
#include "simspace/safety/impact_predictor.hpp"

namespace simspace::safety {

/// Along- and cross-range half-widths of a part's impact dispersion (header comment).
struct Footprint {
  bool computed = false;
  double along_range_half_width_m = ImpactPoint::k_nan;  ///< [m]
  double cross_range_half_width_m = ImpactPoint::k_nan;  ///< [m]
  /// The along-range direction at the impact, clockwise from north [rad].
  double along_bearing_rad = ImpactPoint::k_nan;
};

/// The flight of one jettisoned part.
struct PartImpact {
  std::string part;                   ///< the stage or item name
  std::string phase;                  ///< the phase whose jettison dropped it
  DebrisConfig debris;                ///< its `debris:` data (defaults when absent)
  double reference_area_m2 = 0;       ///< the S it was flown with (debris data or default)
  double mass_kg = 0;                 ///< its mass at separation [kg]
  double separation_time_s = 0;       ///< mission time of the separation [s]
  BallisticState separation;          ///< ECI state at separation
  ImpactPoint impact;                 ///< where it lands (exists = false: it stays up)
  Footprint footprint;                ///< dispersion of the impact
  std::vector<BallisticState> track;  ///< its fall, one state per accepted step [ECI]
};

/// One sample of the vehicle's IIP trace, per trajectory row.
struct IipSample {
  double t_s = 0.0;    ///< mission time of the row [s]
  ImpactPoint impact;  ///< exists, latitude_rad, longitude_rad, time of flight, range
};

/// The footprint of a part flown nominally to `nominal` (header comment).
Footprint part_footprint(const ImpactPredictor& predictor, const PartImpact& part);

}  // namespace simspace::safety
