#pragma once
/// The level-2 trajectory optimisation of paper §3.2 (eq. 57-60) on the flight simulator: a
/// decision vector x = {a_1 .. a_w, d_1 .. d_q} (eq. 58: steering parameters and design
/// variables, whatever the caller maps them to) is flown by a caller-supplied simulation, and
/// the objective, terminal constraints and path constraints are read from the run's
/// trajectory columns (sim/trajectory.hpp, docs/outputs.md).
///
/// This layer does not know mission files: `MissionNlp::simulate` turns a vector of design
/// values (in SI) into a run. io/mission_problem.hpp builds it from a problem file by writing
/// the values into the mission's keys; tests build it from C++ models directly.

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/nlp/method_of_multipliers.hpp"
#include "simspace/nlp/nlp_problem.hpp"
#include "simspace/nlp/path_constraint.hpp"
#include "simspace/sim/flight_sensitivity.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::trajopt {

/// One optimised quantity of the decision vector, in SI units.
struct DesignVariable {
  std::string name;      ///< label used in outputs (unique)
  double initial = 0.0;  ///< starting value [SI]
  double lower = -std::numeric_limits<double>::infinity();  ///< bound [SI]
  double upper = std::numeric_limits<double>::infinity();   ///< bound [SI]
  /// Characteristic size [SI] > 0: the solvers see x / scale (order one). The default chosen
  /// by `default_scale` is the bound range, or max(|initial|, 1) without finite bounds.
  double scale = 0.0;
};

/// Where in a run a terminal value is read.
struct RunInstant {
  enum class Kind {
    start,      ///< the first trajectory row (lift-off)
    end,        ///< the last trajectory row (the final event of the run)
    phase_end,  ///< the event that ended phase `phase`
  };
  Kind kind = Kind::end;
  std::string phase;  ///< for phase_end
};

/// A value of a finished run: trajectory column `column` (in SI, e.g. m, rad)
/// at `at`; or, when `derived`, the run's derived value `column` (sim::RunResult::
/// derived_values, a value of the whole run that the simulation computed after the flight).
struct RunValue {
  std::string column;
  RunInstant at;
  bool derived = false;
};

/// Which side of a value a constraint keeps.
enum class ConstraintSense {
  equal,     ///< value == target
  at_least,  ///< value >= target
  at_most,   ///< value <= target
};

/// A terminal constraint (eq. 57's h or g on the end conditions): value (sense) target, where
/// value is a run value or a design variable.
struct TerminalConstraint {
  std::string label;            ///< name in outputs
  RunValue value;               ///< the constrained quantity [SI] ...
  int design_variable = -1;     ///< ... or, if >= 0, this design variable [SI]
  ConstraintSense sense = ConstraintSense::equal;
  double target = 0.0;     ///< in the units of the value [SI]
  double scale = 1.0;      ///< characteristic size > 0 (same units): the NLP sees value / scale
  double tolerance = 0.0;  ///< acceptable |violation| (same units) >= 0: the stopping test
};

/// A path constraint xi(t) >= 0 on a trajectory column over the whole flight or some phases,
/// turned into one inequality by the transformation functional of eq. 59
/// (`path_constraint_functional`): xi = (limit - value) / scale for an upper limit,
/// (value - limit) / scale for a lower one, sampled at every trajectory row.
struct PathConstraint {
  std::string label;
  std::string column;                  ///< e.g. "qbar", "q_alpha", "axial_load_factor"
  ConstraintSense sense = ConstraintSense::at_most;  ///< at_most or at_least (not equal)
  double limit = 0.0;                  ///< [SI], the column's unit
  double scale = 1.0;                  ///< [SI] > 0
  double tolerance = 0.0;              ///< acceptable excess of the limit [SI] >= 0
  std::vector<std::string> phases;     ///< only rows of these phases; empty: every row
  nlp::PathConstraintConstants constants;   ///< A, B, C_max, C_min of eq. 59 (xi in scaled units)
};

/// The objective: minimise or maximise a run value or a design variable.
struct MissionObjective {
  bool maximise = false;
  RunValue value;            ///< run value [SI] ...
  int design_variable = -1;  ///< ... or, if >= 0, this design variable [SI]
  double scale = 1.0;        ///< characteristic size > 0: the NLP minimises +-value / scale
};

/// The simulation of one decision vector: design values in SI (same order as `variables`).
/// It may throw InputError (a value the mission rejects); a run that stops early (ground
/// impact, numerical failure) is returned as such and read at its last row.
using MissionSimulation = std::function<sim::RunResult(const std::vector<double>& values_si)>;

/// Flies `values_si` on from the start of phase `phase` of `base`, a run of the same problem
/// that kept its checkpoints (sim::resume_mission): valid when the values differ from base's
/// only in variables whose MissionNlp::first_phase is `phase` or later.
using MissionResumption = std::function<sim::RunResult(
    const std::vector<double>& values_si, const sim::RunResult& base, std::size_t phase)>;

/// A simulation and its resumption, for one thread.
struct MissionRuns {
  MissionSimulation simulate;
  MissionResumption resume;  ///< may be empty
};

/// Eq. 57-58 on the simulator.
struct MissionNlp {
  std::vector<DesignVariable> variables;
  MissionObjective objective;
  std::vector<TerminalConstraint> terminal;
  std::vector<PathConstraint> path;
  MissionSimulation simulate;
  /// Makes another simulation, independent of `simulate` and of every other one made (its own
  /// copy of whatever a run writes into), so that the runs of one gradient can fly on several
  /// threads. Empty: every run is flown by `simulate`, on the calling thread.
  std::function<MissionRuns()> make_simulation;
  /// Resumption of a run (may be empty): a run whose values differ from a cached run's only
  /// in variables that act from some phase on is flown from that phase's start, with the
  /// cached run's rows before it; the result is the same as a whole run's.
  MissionResumption resume;
  /// The first phase each variable can change (its key lies below phases[i]): i, or -1 when it
  /// changes the whole run (a vehicle, launch or environment key). Empty: all -1.
  std::vector<int> first_phase;
  /// Flies `values_si` with the derivatives `request` asks for, from one sensitivity run
  /// (sim/flight_sensitivity.hpp; io builds it through the problem's parameter handles).
  /// Empty: the problem's derivatives are differences of runs only.
  std::function<sim::SensitivityRunResult(const std::vector<double>& values_si,
                                          const sim::SensitivityRunOptions& request)>
      fly_sensitivities;
};

/// How to solve it.
struct MissionNlpOptions {
  /// "multipliers" (eq. 60, with `minimiser` as the inner step) or "nlopt:<ALG>" for an NLopt
  /// algorithm with its own constraint handling (LD_SLSQP, LN_COBYLA), as a cross-check.
  std::string method = "multipliers";
  std::string minimiser = "bfgs";  ///< inner minimiser (make_minimiser names)
  nlp::MultiplierOptions multipliers;   ///< outer loop; violation_tol is set from the tolerances
  nlp::UnconstrainedOptions inner;      ///< inner minimiser stopping tests
  /// Budget of runs of the whole solve, >= 1: every outer iteration and inner minimisation,
  /// difference points included. When it is spent the solve stops, not converged, at the
  /// best point flown. (The inner minimisations of the method of multipliers also stop at
  /// inner.max_evaluations each.)
  int max_simulations = 20000;
  /// Threads that fly the runs of one gradient (or step study) together, when the problem
  /// can make simulations (MissionNlp::make_simulation): 0 one per hardware thread, 1 none.
  /// The result does not depend on it.
  int threads = 0;
  /// Choose each variable's difference step by a step study at the initial point
  /// (nlp/step_study.hpp) instead of inner.differences.relative_step.
  bool study_difference_steps = false;
  /// Resume runs from a cached run's phase checkpoint where the problem allows it
  /// (MissionNlp::resume); the result does not depend on it.
  bool resume_runs = true;
  /// The objective's gradient and the constraints' Jacobians from one sensitivity run per
  /// point (MissionNlp::fly_sensitivities) instead of differences of runs
  /// (`solver.derivatives: sensitivities`). The values stay those of the plain runs.
  bool sensitivities = false;
};

/// One simulated decision vector, as recorded in the history.
struct MissionEvaluation {
  int simulation = 0;               ///< 1-based count of runs so far
  std::vector<double> values_si;    ///< design values
  double objective = 0.0;           ///< objective value [SI] (not scaled, not negated)
  double max_violation = 0.0;       ///< largest violation / tolerance (<= 1: within tolerance)
  std::vector<double> constraints;  ///< each terminal value then each path functional T_s
  sim::StopReason stop = sim::StopReason::completed;
};

/// One outer iteration, for the history CSV and progress lines.
struct MissionIterate {
  int iteration = 0;              ///< 1-based outer iteration
  MissionEvaluation point;        ///< the iterate at its end
  int simulations = 0;            ///< runs so far
  double max_penalty = 0.0;       ///< largest penalty constant after the Powell update
  std::string inner_message;      ///< why the inner minimisation stopped
};

/// The outcome. values_si, best and run are those of the point returned (see
/// solve_mission_nlp), which need not be the point the solver stopped at (nlp.x).
struct MissionNlpResult {
  bool converged = false;
  std::string message;
  std::vector<double> values_si;          ///< design values of the point returned
  MissionEvaluation best;                 ///< evaluation at values_si
  sim::RunResult run;                     ///< the run at values_si
  nlp::NlpResult nlp;                     ///< the scaled NLP's result (its end point, multipliers)
  std::vector<MissionIterate> iterations; ///< one per outer iteration
  int simulations = 0;                    ///< runs used
  int resumed_simulations = 0;            ///< of which flown on from a cached run's checkpoint
  /// The difference step of each variable [SI] (from the step study, or the relative rule at
  /// the initial point), and the runs the study used (0 without one).
  std::vector<double> difference_steps_si;
  int step_study_simulations = 0;
  int sensitivity_runs = 0;  ///< runs flown with their derivatives (sensitivities)
  double wall_time_s = 0.0;
};

/// The default scale of a design variable (see DesignVariable::scale).
double default_scale(const DesignVariable& variable);

/// Checks the definition: at least one variable, unique names, lower <= initial <= upper,
/// scales and tolerances > 0 / >= 0, design-variable indices in range, known trajectory
/// columns (sim::column_index), path constraints not `equal`. Throws InputError naming
/// "problem.<field>".
void validate(const MissionNlp& problem);

/// Throws InputError (key "solver.method") unless `method` is "multipliers" or "nlopt:" and
/// one of NLopt's algorithm names: for checking the name when a problem is read.
void check_method_name(const std::string& method);

/// Throws InputError (key "solver.minimiser") unless `minimiser` names an inner minimiser of
/// nlp::make_minimiser (bfgs, nelder_mead, nlopt:<local algorithm>).
void check_minimiser_name(const std::string& minimiser);

/// Reads a run value; a phase_end whose phase never ended reads the last row. Throws
/// InputError for an unknown column.
double read_run_value(const sim::RunResult& run, const RunValue& value);

/// |violation| of a terminal constraint for `value` [SI]: |value - target| for an
/// equality, the shortfall beyond the bound for an inequality (0 when met).
double terminal_violation(const TerminalConstraint& constraint, double value);

/// The extreme of a path constraint's column over the rows it applies to (its phases): the
/// largest value for an upper limit, the smallest for a lower one; -inf / +inf when no row
/// applies. Throws InputError for an unknown column.
double path_extreme(const sim::RunResult& run, const PathConstraint& constraint);

/// Evaluates one decision vector (runs the simulation once).
MissionEvaluation evaluate_mission(const MissionNlp& problem, const std::vector<double>& values_si);

/// Called after each outer iteration (progress lines).
using MissionProgress = std::function<void(const MissionIterate&)>;

/// Solves the problem from the variables' initial values. The NLP sees x_i / scale_i, the
/// objective +-value / scale, and each constraint (value - target) / scale; the outer loop
/// stops when every |violation| <= its tolerance and the multipliers settle. Runs are cached
/// per decision vector, so objective and constraints at one x cost one simulation.
///
/// Returns the solver's end point when the solver converged there within every constraint
/// tolerance (`converged` true). Otherwise (its own test not met, the run budget spent, or its
/// end point outside the tolerances) it returns the best point flown: among all runs of the
/// solve (iterates, line-search trials, difference points) within every constraint tolerance
/// (max_violation <= 1), the one with the best objective; when no run is, the one with the
/// smallest max_violation; the message then names its run.
MissionNlpResult solve_mission_nlp(const MissionNlp& problem, const MissionNlpOptions& options,
                                   const MissionProgress& progress = {});

}  // namespace simspace::trajopt
