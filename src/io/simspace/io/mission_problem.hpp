#pragma once
/// Trajectory-optimisation problem files (level 2 of paper §3.2, `simspace optimize --level 2`,
/// docs/optimization.md "Problem files: mission NLP"): a mission, design variables that are
/// keys of that mission, an objective and terminal and path constraints read from the
/// trajectory columns (docs/outputs.md). Every evaluation writes the design values into a copy
/// of the mission's tree through parameter handles (io::MissionParameters: a phase's keys rebuild
/// that phase alone) and flies it, so any numeric mission key can be optimised: steering
/// parameters, phase durations (a free final time), the launch azimuth, the payload mass,
/// propellant loads of strap-ons and core stages.

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "simspace/io/config_node.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/safety/range_safety_config.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::io {

/// One mission key driven by a design variable.
struct DesignKey {
  std::string key;           ///< key path in the mission, e.g. "vehicle.items[0].mass"
  double coefficient = 1.0;  ///< plain number: the key moves by coefficient x the design value
  double base_si = 0.0;      ///< the mission's value of the key [SI] (used by KeyMode::offset)
  SourceLocation where;      ///< the key's entry in the problem file
  /// The unit the optimised mission writes the key in: the unit of the mission's value of the
  /// key ("deg/s" for "-2.2 deg/s"); for a plain number or no value, that of the variable's
  /// initial value or bounds in the problem file; "" when neither has one (then angles in deg,
  /// other quantities in SI).
  std::string unit;
};

/// How a design value d becomes the values of its keys (docs/optimization.md).
enum class KeyMode {
  value,   ///< key = coefficient x d
  offset,  ///< key = the mission's value of the key + coefficient x d
};

/// A design variable bound to one or several mission keys of one dimension: `key:` is one
/// key with coefficient 1, `keys:` a list of them.
struct MissionKeyVariable {
  std::vector<DesignKey> keys;    ///< at least one, each key at most once in a problem
  KeyMode mode = KeyMode::value;  ///< how the variable's value becomes the keys'
  Dimension dim;                  ///< of the variable and of every key (mission values, bounds)
};

/// A loaded problem: the NLP (whose `simulate` flies the mission) and what is needed to
/// write the optimised mission.
struct MissionProblem {
  std::filesystem::path problem_file;
  std::filesystem::path mission_file;  ///< the mission the problem names
  ConfigNode mission_tree;             ///< the mission as the optimisation flies it (with `runs.set`)
  std::vector<MissionKeyVariable> keys;  ///< one per design variable, in their order
  trajopt::MissionNlp nlp;
  trajopt::MissionNlpOptions options;
  int runs_dof = 0;  ///< the dof of the optimisation's runs (3 or 6; 0: as the mission says)
  /// Models every evaluation's build shares (filled by the first build, then only read).
  std::shared_ptr<SharedModels> shared = std::make_shared<SharedModels>();
  /// The design keys as parameter handles on the mission tree: what every evaluation applies
  /// its values through (mission_parameters.hpp).
  std::shared_ptr<MissionParameters> parameters;
  /// The mission's `range_safety:` section, for the range-safety values the problem reads.
  safety::RangeSafetyConfig range_safety;
};

/// True if a problem tree has a trajectory (mission) part: a `mission:` key.
bool has_mission_problem(const ConfigNode& root);

/// Checks that a problem file's tree has a part `level` (1 or 2) can solve (a `staging:`
/// section, levels 1 and 2; a mission part, level 2) and no unknown top-level key; loads and
/// returns the mission part for level 2 (null otherwise: its keys are then ignored). Reported
/// before any output is written; the caller reads `staging:` and calls root.require_all_used().
std::shared_ptr<MissionProblem> read_problem(const ConfigNode& root,
                                             const std::filesystem::path& problem_file, int level);

/// Reads the mission part of a problem file (keys `mission`, `runs`, `design_variables`,
/// `objective`, `constraints`, `solver`), loads the mission, checks that it builds and flies
/// with the initial design values, and returns the problem. Marks the keys it reads; the
/// caller calls root.require_all_used(). Bad input throws InputError (file, line, key).
std::shared_ptr<MissionProblem> load_mission_problem(const ConfigNode& root,
                                                     const std::filesystem::path& problem_file);

/// The values of the mission keys for the design values `values_si` (SI), key by key in the
/// order of `problem.keys` and their `keys`: what the parameter handles are given.
std::vector<double> key_values(const MissionProblem& problem,
                               const std::vector<double>& values_si);

/// The mission with `values_si` written into the design keys, built (as `simspace run`
/// would build it from that tree).
std::shared_ptr<sim::MissionConfig> build_with_values(const MissionProblem& problem,
                                                      const std::vector<double>& values_si);

/// The text of a mission file that restates `problem.mission_file` (by `include:`, relative
/// to `dir`) with the design keys set to `values_si` (a `set:` map): the file `simspace run`
/// flies. Each key is written in its DesignKey::unit, as the shortest decimal that reads back
/// as the same double in that unit (within an ulp or two in SI after the unit's factor).
std::string optimised_mission_text(const MissionProblem& problem,
                                   const std::vector<double>& values_si,
                                   const std::filesystem::path& dir);

/// Writes the outputs of a solved problem into `dir` (created if needed): `mission.yaml`
/// (optimised_mission_text), `history.csv` (one row per outer iteration: iteration, runs,
/// objective, largest violation / tolerance, every design variable and constraint value with
/// units), `summary.json` (returned too) and the optimum's `trajectory.csv` as flown by the
/// optimisation's runs.
nlohmann::json write_mission_optimisation(const MissionProblem& problem,
                                          const trajopt::MissionNlpResult& result,
                                          const std::filesystem::path& dir);

/// One progress line for an outer iteration.
std::string progress_line(const MissionProblem& problem, const trajopt::MissionIterate& iterate);

}  // namespace simspace::io
