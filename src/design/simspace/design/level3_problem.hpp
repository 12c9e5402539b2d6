#pragma once
/// Level 3's trajectory step, Alg(J', C', V') (docs/design.md): the mission NLP of a problem
/// file written from the requirements — the payload and the template's free values, maximum
/// payload, the target orbit and the limits as constraints — solved pass by pass on the full
/// simulator (each pass from the one before's optimum).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "simspace/design/design_job.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::design {

/// What level 3 carries from one step to the next.
struct Level3State {
  std::vector<StageMasses> stages;  ///< the vehicle flown (vehicle.yaml)
  double payload_kg = 0.0;          ///< its payload at the start of a step
  /// Per trajectory variable: its start as a quantity text ("" the template's value).
  std::vector<std::string> initial;
  std::shared_ptr<io::MissionProblem> problem;  ///< the last pass's problem
  trajopt::MissionNlpResult last;               ///< and its result
  int six_dof_runs_last = 0;                    ///< 6-DOF runs of the last step
  std::vector<double> pass_payload_kg;          ///< the last step's payload after each pass
  std::vector<bool> pass_converged;             ///< and whether each pass converged
};

/// The tolerances level 3 solves the limits to, and which a 6-DOF flight's limits are checked
/// with: a fraction of each maximum, and the propellant reserve's [kg].
inline constexpr double k_limit_relative_tolerance = 0.002;
inline constexpr double k_reserve_tolerance_kg = 0.5;

/// Which of the two algorithms a step runs.
enum class Level3Step {
  trajectory,  ///< Alg(J', C', V'): the payload and the template's free values, maximum payload
  profile,     ///< Alg(J'', C'', V''): the stage propellant loads, minimum lift-off mass
  joint,       ///< both at once: V' and V'' in one NLP (the objective of the profile)
};

/// The state level 3 starts from: level 2's design, the template's trajectory values.
Level3State start_level3(const DesignRequirements& req, const LevelRecord& level2);

/// The text of pass `pass`'s problem file, whose mission is `mission` (relative to the file).
std::string level3_problem_text(const DesignRequirements& req, const Level3Pass& pass,
                                const Level3State& state, const std::string& mission, Level3Step step);

/// Solves one step, pass by pass (the first `passes` of the requirements), on the vehicle of `state` (written in dir/vehicle.yaml); a
/// trajectory step writes dir/mission.yaml (the template with the optimum's values), a profile
/// step flies that mission and changes the state's stage masses. Each pass's problem is
/// dir/level3/cycle<c>_<step><p>.yaml, its outputs in the folder of that name. Throws
/// InputError for a free value that changes nothing in the flight.
LevelRecord level3_step(const DesignRequirements& req, const std::filesystem::path& dir, int cycle,
                        Level3State& state, const DesignProgress& progress, Level3Step step,
                        std::size_t passes);

}  // namespace simspace::design
