#pragma once
/// The explicit guidance of a phase in flight (docs/guidance.md, "Explicit guidance"): at the
/// phase start and then every guidance cycle it takes the vehicle's state, the thrust and flow
/// of the engines burning and the propellant left, solves the insertion problem
/// (guidance/explicit_guidance.hpp) from the previous solution, and writes the new thrust-
/// direction program into the discrete state; below the freeze time it keeps the last
/// solution to cut-off, at t_ref + t_go.

#include <cstddef>
#include <optional>
#include <string>

#include "simspace/guidance/explicit_guidance.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {

class GuidanceCycle {
 public:
  /// For phase `p` of `model`'s mission, which must have an explicit guidance.
  GuidanceCycle(const FlightModel& model, std::size_t p);

  /// Solves at (t, x) (evaluating `system` there) and sets `ds`'s steering program. The first
  /// call engages: it fixes the target plane and checks the target against the current orbit.
  /// NumericalError naming the phase, its guidance key (with its file and line when known)
  /// and the time when there is no solution: no liquid engine burning, a solid motor burning,
  /// a plane no burn can reach, a target below the current perigee, a burn longer than the
  /// propellant allows, or no convergence.
  void update(FlightSystem& system, DiscreteState& ds, double t_s, const VecX& x);

  /// The next guidance cycle's mission time; empty once frozen.
  std::optional<double> next_cycle_s() const noexcept { return next_cycle_s_; }
  /// The cut-off time of the current solution, t_ref + t_go [s]; empty before the first update.
  std::optional<double> cutoff_s() const noexcept { return cutoff_s_; }
  int cycles() const noexcept { return cycles_; }  ///< solves so far

 private:
  /// The burns to predict (burn_plan.hpp); fails the guidance when they cannot be.
  guidance::BurnModel burn_model(const FlightSystem& system, const DiscreteState& ds,
                                 const VecX& x, double t_s) const;
  void engage(const guidance::PoweredState& now, double t_s);
  /// target.flown_apsides: moves the osculating target by the drift of the apsides over the
  /// coast after the predicted cut-off (guidance::flown_apsides) and solves again.
  guidance::ExplicitSolution correct_for_coast(const guidance::PoweredState& now,
                                               const guidance::BurnModel& burn,
                                               const guidance::ExplicitSolution& s, double t_s);
  [[noreturn]] void fail(double t_s, const std::string& why) const;

  const FlightModel& model_;
  std::size_t phase_;
  const guidance::ExplicitGuidanceConfig& config_;
  std::size_t through_;  ///< the phase whose burn the guidance cuts off (this one or later)
  std::optional<guidance::ExplicitGuidance> solver_;  // built at engagement
  std::optional<guidance::ExplicitSolution> last_;
  std::optional<double> next_cycle_s_;
  std::optional<double> cutoff_s_;
  int cycles_ = 0;
  double osculating_rp_m_ = 0.0;  ///< orbit target: the osculating perigee radius aimed at
  double osculating_ra_m_ = 0.0;  ///< and apogee radius (flown_apsides corrects them)
};

}  // namespace simspace::sim
