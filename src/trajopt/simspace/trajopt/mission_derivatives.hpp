#pragma once
/// The derivatives of a mission NLP's functions (eq. 57: its objective, terminal constraints
/// and eq. 59 path functionals) with respect to the design values, from one sensitivity run
/// of the flight (sim/flight_sensitivity.hpp) instead of n + 1 runs.

#include <string>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/sim/flight_sensitivity.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::trajopt {

/// The problem's functions at one design point and their gradients [per SI unit of each
/// design value]: values as the problem reads them, before its scaling.
struct MissionDerivatives {
  double objective = 0.0;            ///< the objective's value [SI] (not negated)
  VecX d_objective;                  ///< its gradient (n)
  std::vector<double> terminal;      ///< each terminal constraint's value [SI]
  MatX d_terminal;                   ///< their gradients (rows)
  std::vector<double> path;          ///< each path constraint's functional T_s (eq. 59)
  MatX d_path;                       ///< their gradients (rows)
};

/// The columns a sensitivity run must report for `problem`'s objective and constraints, with
/// the run's samples when a path constraint (or a value at the start) needs them. InputError
/// (key "solver.derivatives") for a value a sensitivity run does not differentiate: a
/// derived value of the run (range safety).
sim::SensitivityRunOptions sensitivity_request(const MissionNlp& problem);

/// The problem's functions and gradients from `run`, a sensitivity run at `values_si` flown
/// with `request` (sensitivity_request). As read_run_value reads them, a value at the end of a
/// run that stopped early (a ground impact) or of a phase that never ended is the last
/// instant's, with its derivative there.
MissionDerivatives mission_derivatives(const MissionNlp& problem,
                                       const std::vector<double>& values_si,
                                       const sim::SensitivityRunResult& run,
                                       const sim::SensitivityRunOptions& request);

}  // namespace simspace::trajopt
