#pragma once
/// `simspace design` (docs/design.md): the optimisation hierarchy of the paper (§3) as one job,
/// from requirements to a vehicle and mission that `simspace run` flies in 6-DOF.
///
///   level 1  analytic staging + HSTE trajectory, discrete-step sizing      (§3.1)
///   level 2  staging with losses iterated with the HSTE trajectory          (§3.2, eq. 49-56)
///   level 3  the cyclic iteration on the full simulator:
///              Alg(J', C', V')   trajectory: the template's free values and the payload,
///                                maximum payload to the orbit within the limits (the mission
///                                NLP, solved pass by pass: e.g. 3-DOF then 6-DOF);
///              Alg(J'', C'', V'') profile: the stage split of minimum lift-off mass for the
///                                required payload (eq. 41-43) with each stage's velocity
///                                losses as the last trajectory flew them (eq. 49-56 in
///                                flown form: c'_j = c_j (1 - loss_j / ideal_j));
///            cycled until no stage mass moves more than the tolerance and the trajectory
///            carries the required payload.
/// Every level's design is written and flown in 6-DOF; its orbit miss is in levels.csv.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "simspace/design/requirements.hpp"
#include "simspace/design/vehicle_text.hpp"

namespace simspace::design {

/// A design flown in 6-DOF with the mission template.
struct OrbitMiss {
  bool flown = false;      ///< false for a step whose design is sized, not flown
  bool completed = false;
  std::string status;
  double perigee_altitude_m = 0.0, apogee_altitude_m = 0.0, inclination_rad = 0.0;
  double perigee_miss_m = 0.0, apogee_miss_m = 0.0, inclination_miss_rad = 0.0;
  bool speed_target = false;                     ///< the target is a speed (no orbit)
  double speed_m_s = 0.0, speed_miss_m_s = 0.0;  ///< inertial speed at the end, and its miss
  double max_dynamic_pressure_pa = 0.0;
  double max_axial_load_factor = 0.0;  ///< in g0
  double max_q_alpha_pa_rad = 0.0;
  double propellant_left_kg = 0.0;     ///< in the attached tanks at the end
  /// The largest miss in perigee or apogee [m] (infinite when the flight did not complete).
  double largest_miss_m() const;
};

/// One row of levels.csv: a level's (or a cycle's) design.
struct LevelRecord {
  std::string level;  ///< "1", "2", "3"
  int cycle = 0;      ///< level 3's cycle, 0 for levels 1 and 2
  std::string step;   ///< what produced it: sizing, losses, trajectory, profile
  std::string note;   ///< why a level's own design was not kept (empty otherwise)
  double liftoff_mass_kg = 0.0;
  double payload_kg = 0.0;
  std::vector<StageMasses> stages;
  OrbitMiss miss;     ///< flown in 6-DOF
  double max_violation = 0.0;  ///< level 3's largest constraint miss / tolerance (0 otherwise)
  int runs = 0;       ///< simulator (or HSTE) runs of this step
  double seconds = 0.0;
};

struct DesignResult {
  bool met = false;    ///< the final design reaches the orbit within tolerance, limits met
  std::string message;
  std::vector<LevelRecord> records;
  int six_dof_runs = 0;
  double seconds = 0.0;
  int final_cycle = 0;  ///< the level-3 cycle whose design is written
};

/// Progress: one line per level and per cycle.
using DesignProgress = std::function<void(const std::string& line)>;

/// Runs the job and writes vehicle.yaml, mission.yaml (with mission_template.yaml and the
/// level-3 problem files it was solved with), levels.csv and summary.json into `dir`.
/// Throws InputError for requirements no vehicle meets (an orbit the stages cannot reach, a
/// free value with no effect on the flight).
DesignResult run_design(const DesignRequirements& req, const std::filesystem::path& dir,
                        const DesignProgress& progress);

}  // namespace simspace::design
