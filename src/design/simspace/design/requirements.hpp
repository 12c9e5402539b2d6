#pragma once
/// The requirements of `simspace design` (docs/design.md): what a designer knows before a
/// vehicle exists — payload, target orbit, the stages' propulsion and structure, a mission
/// template flown by the designed vehicle, the free trajectory values and the limits — read
/// from a requirements file. Everything is SI; a bad value is an InputError naming the file,
/// line and key.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "simspace/io/config_node.hpp"

namespace simspace::design {

/// What the design minimises.
enum class DesignObjective {
  min_liftoff_mass,  ///< the lightest vehicle that carries `payload_kg` to the orbit
  max_payload,       ///< the largest payload a vehicle of `liftoff_mass_kg` carries there
};

/// One stage's propulsion and structure (bottom first).
struct StageRequirement {
  std::string name;               ///< the stage's name in the vehicle; its motor is <name>_motor
  bool solid = true;              ///< solid motor (thrust curve) or liquid engine
  double isp_vacuum_s = 0.0;      ///< > 0
  double isp_sea_level_s = 0.0;   ///< in (0, isp_vacuum_s]
  double thrust_to_weight = 0.0;  ///< vacuum thrust over g0 x the mass at ignition, > 0
  double structural_ratio = 0.0;  ///< dry / (dry + propellant), in (0, 1)
  double diameter_m = 0.0;        ///< > 0
  double propellant_density_kg_m3 = 1750.0;  ///< bulk density of the load, for its length
  double drag_coefficient = 0.3;             ///< level 1-2's constant CD on the stack's area
  /// Solids: the thrust at equally spaced instants of the burn, relative (scaled so that the
  /// burn's vacuum impulse is propellant x Isp x g0).
  std::vector<double> thrust_shape;
  SourceLocation where;
};

/// An inert part above the top stage (payload adapter, heat shield, fairing).
struct ItemRequirement {
  std::string name;
  double mass_kg = 0.0;
  double length_m = 1.0;
  /// The stage it is jettisoned with (index; -1: carried to orbit). Sizing counts it as that
  /// stage's structure (docs/design.md).
  int jettisoned_with = -1;
};

/// A free value of the trajectory (V'), a key of the mission template: its problem-file
/// entry as written (bounds, scale) with the file position it came from.
struct TrajectoryVariable {
  std::string name;
  std::string key;
  std::string lower, upper, scale;  ///< quantities as written ("5 deg"); scale may be empty
  SourceLocation where;
};

/// The target orbit, or (`speed_m_s`) a speed at the end: a free-space or ideal-velocity study
/// with no orbit (no HSTE trajectory then: levels 1 and 2 are the analytic staging).
struct TargetOrbit {
  std::optional<double> speed_m_s;          ///< inertial speed at the end [m/s]
  double speed_tolerance_m_s = 1.0;         ///< of the 6-DOF flight
  double perigee_altitude_m = 0.0;  ///< above the equatorial radius
  double apogee_altitude_m = 0.0;
  double inclination_rad = 0.0;
  double tolerance_m = 2000.0;       ///< the design's 6-DOF orbit must be inside this
  double inclination_tolerance_rad = 0.05 * 3.141592653589793 / 180.0;
};

/// Path limits of the flight (absent: not limited).
struct FlightLimits {
  std::optional<double> max_dynamic_pressure_pa;
  std::optional<double> max_axial_load_factor;  ///< in g0
  std::optional<double> max_q_alpha_pa_rad;
  std::optional<double> min_propellant_reserve_kg;  ///< left at the end
};

/// Level 1's HSTE ascent profile (docs/optimization.md, "HSTE trajectory").
struct HsteRequirement {
  double vertical_rise_s = 10.0;
  double pitch_over_s = 10.0;
  double kick_rad = 0.035;
  double first_ideal_velocity_m_s = 9000.0;
  /// The HSTE's end point: horizontal at this altitude at circular speed (a direct-injection
  /// equivalent for a mission that coasts to its orbit); absent: the target's perigee at the
  /// target ellipse's perigee speed.
  std::optional<double> injection_altitude_m;
};

/// One pass of level 3 on the full simulator: its dof and the `runs.set` entries (text).
struct Level3Pass {
  int dof = 6;
  std::vector<std::pair<std::string, std::string>> set;  ///< key path -> YAML value text
  /// `solver:` entries (docs/optimization.md) over the defaults of docs/design.md.
  std::vector<std::pair<std::string, std::string>> solver;
  int max_runs = 2000;
};

struct DesignRequirements {
  std::filesystem::path file;
  std::string name;
  DesignObjective objective = DesignObjective::min_liftoff_mass;
  double payload_kg = 0.0;       ///< required (min_liftoff_mass) or first guess (max_payload)
  double liftoff_mass_kg = 0.0;  ///< max_payload only
  double payload_lower_kg = 0.0, payload_upper_kg = 0.0;  ///< level 3's payload bounds
  TargetOrbit target;
  std::vector<StageRequirement> stages;
  std::vector<ItemRequirement> items;
  std::filesystem::path mission_template;  ///< absolute
  std::vector<TrajectoryVariable> trajectory;
  FlightLimits limits;
  HsteRequirement hste;
  std::vector<Level3Pass> level3;  ///< flown in order, each from the last one's optimum
  int max_cycles = 4;
  double mass_tolerance_kg = 1.0;  ///< cycles end when no stage mass moves more
  double payload_tolerance_kg = 0.2;  ///< and the trajectory carries the payload less at most this
  /// Rounds with every level-3 pass after the cycles on the first (each a trajectory step on
  /// the full model, then, if it misses the payload, the profile re-sized and cycled again).
  int full_rounds = 2;
  /// After the cycles, one NLP over V' and V'' together on the first pass (the simultaneous
  /// form of the same problem), before the full rounds.
  bool joint = true;
  /// The profile step moves each stage's propellant by at most this fraction per cycle.
  double profile_step = 0.15;
  SourceLocation target_where, stages_where;  ///< for messages about the whole target or stages
};

/// Reads a requirements file (docs/design.md). Every key must be known; throws InputError.
DesignRequirements read_requirements(const std::filesystem::path& file);

/// The same from a tree already loaded from `file` (the fuzzer's entry).
DesignRequirements read_requirements(const io::ConfigNode& root, const std::filesystem::path& file);

/// The name of stage `s`'s motor in the written vehicle.
std::string motor_name(const StageRequirement& s);

}  // namespace simspace::design
