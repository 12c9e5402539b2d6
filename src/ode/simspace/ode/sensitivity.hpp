#pragma once
/// Forward sensitivities of a discrete solution: the derivatives, with respect to m parameters
/// p, of the state that the fixed-step rk4 loop of integrate.hpp produces, from one run instead
/// of the m + 1 (forward) or 2m (central) runs of finite differences.
///
/// What is differentiated is the numerical solution itself, step by step ("internal numerical
/// differentiation", Bock 1981; the discrete tangent of Hairer, Norsett & Wanner, Solving ODEs
/// I, §I.14, for the continuous case): each rk4 stage carries its tangent, the dense output
/// that locates an event is differentiated as the polynomial it is, and an event's time
/// follows from the implicit function theorem. The result equals, to rounding, the limit of
/// finite differences of integrate() runs with the same step and a vanishing event tolerance,
/// so an optimiser sees the derivative of the function it evaluates.
///
/// Equations (x' = f(t, x; p), s = d/dp of what follows it, a 1 x m or n x m tangent):
/// - a step from (t_n, x_n) of size h, with tangents (dt_n, dx_n) and dh (0, except the step
///   that lands on a parameter-dependent end time, where dh = dt_end - dt_n):
///     t_i = t_n + c_i h,  dt_i = dt_n + c_i dh;
///     x_i = x_n + h sum_j a_ij k_j,  dx_i = dx_n + h sum_j a_ij dk_j + (sum_j a_ij k_j) dh;
///     k_i = f(t_i, x_i),  dk_i = f_t dt_i + f_x dx_i + f_p      (SensitivitySystem);
///     x_n+1 = x_n + h sum b_i k_i,  dx_n+1 = dx_n + h sum b_i dk_i + (sum b_i k_i) dh;
/// - the cubic Hermite dense output H(t) on [t_n, t_n+1] (one_step.hpp) at a fixed time t:
///     dH = h00 dx_n + h01 dx_n+1 + h (b10 df_n + b11 df_n+1) + (b10 f_n + b11 f_n+1) dh_n
///          - H_t (dt_n + theta dh_n),   theta = (t - t_n) / h_n, h_n = t_n+1 - t_n,
///   with H_t its time derivative (the grid samples of a path quantity use this);
/// - an event g(t, x; p) = 0 located on H at t_e:
///     dt_e = -(g_x dH(t_e) + g_p) / (g_t + g_x H_t(t_e)),   dx_e = dH(t_e) + H_t dt_e.
/// Times carry derivatives ("total" tangents): a phase started at an event starts at a time
/// that moves with p, and its fixed-size steps move with it. The classic jump condition of a
/// switching time tau, S+ = S- + (f- - f+) dtau/dp (Rozenvasser 1967), then needs no special
/// case: it is what these tangents give when the next phase's right-hand side is f+. A jump
/// of the state at the switch, x+ = phi(x-, p), is applied by the caller: dx+ = phi_x dx- +
/// phi_p, dt unchanged.

#include <functional>
#include <limits>
#include <span>
#include <string>

#include "simspace/math/types.hpp"
#include "simspace/ode/integrate.hpp"
#include "simspace/ode/system.hpp"

namespace simspace::ode {

/// A point of a solution with its derivatives with respect to the m parameters: time t [s],
/// state x (n), dt = dt/dp (1 x m) and dx = dx/dp (n x m).
struct TangentPoint {
  double t = 0.0;
  VecX x;
  RowVecX dt;
  MatX dx;

  /// A start at (t, x) that does not depend on the m parameters (zero tangents).
  static TangentPoint fixed(double t, const VecX& x, int m);
  /// Number of parameters (columns of dx).
  int parameters() const { return static_cast<int>(dt.size()); }
};

/// A system x' = f(t, x; p) that also gives the directional derivatives of f.
class SensitivitySystem : public System {
 public:
  /// Number of parameters m (>= 1).
  virtual int parameters() const = 0;

  /// Writes f(t, x) into dxdt and, for each column j of the tangents,
  /// d_dxdt.col(j) = f_t dt[j] + f_x dx.col(j) + df/dp_j. dxdt and d_dxdt are sized.
  virtual void tangent_derivatives(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                                   VecX& dxdt, MatX& d_dxdt) = 0;
};

/// The partial derivatives of an event function at one point.
struct EventPartials {
  double g_t = 0.0;  ///< dg/dt [unit of g / s]
  VecX g_x;          ///< dg/dx (n)
  RowVecX g_p;       ///< dg/dp (m); may be left empty for a g that does not depend on p
};

/// An end condition g(t, x; p) = 0 crossed in direction dir, with its partial derivatives.
struct SensitivityEvent {
  std::string name;                                                  ///< for reports
  std::function<double(double t, const VecX& x)> g;                  ///< witness function
  std::function<EventPartials(double t, const VecX& x)> partials;   ///< its derivatives
  Direction dir = Direction::either;
};

/// Settings of one sensitivity integration (the fixed-step rk4 of integrate.hpp).
struct SensitivityOptions {
  double step_s = 0.01;  ///< rk4 step [s] (> 0); the last one is shortened onto t_end
  double t_end = 0.0;    ///< end time [s] (>= the start's time, finite)
  /// d t_end / dp (1 x m): a free final time. Empty: the end time does not depend on p.
  RowVecX dt_end;
  /// Width of the final bracket of an event time [s] (> 0). The derivatives treat the located
  /// time as the exact root, so it should be small against the effects looked for.
  double event_time_tol_s = 1e-12;
  double output_interval_s = 0.0;  ///< period of the observer's grid [s]; 0: no grid
  /// Origin of the grid [s] (integrate.hpp's output_origin_s); NaN: the start's time.
  double output_origin_s = std::numeric_limits<double>::quiet_NaN();
  /// Called at the grid times with the dense output and its tangent at that fixed time
  /// (dt = 0), and once at the end (its total tangents). May be empty.
  std::function<void(const TangentPoint&)> observer{};
  bool observe_end = true;  ///< whether the observer is also called at the end
  long max_steps = 10'000'000;  ///< steps after which the call gives up (> 0)
};

/// How and where a sensitivity integration ended.
struct SensitivityResult {
  IntegrateResult::Reason reason = IntegrateResult::Reason::reached_end;
  TangentPoint end;       ///< at t_end or at the event, with total tangents
  int event_index = -1;   ///< the event that ended it, or -1
  long steps = 0;         ///< rk4 steps taken
  long evaluations = 0;   ///< tangent evaluations of the right-hand side
};

/// Integrates x' = f from `start` with rk4 at options.step_s until options.t_end or the first
/// event that crosses zero in its direction (located on the Hermite dense output, as
/// integrate() does), carrying the tangents of the equations above. InputError for bad
/// options (a tangent of the wrong size, a step <= 0, an end before the start); a NaN in the
/// state or a tangent throws NumericalError naming the time; an event whose crossing is
/// tangential (g_t + g_x H_t = 0, no finite dt_e) throws NumericalError naming it.
SensitivityResult integrate_rk4_sensitivities(SensitivitySystem& sys, const TangentPoint& start,
                                              std::span<const SensitivityEvent> events,
                                              const SensitivityOptions& options);

/// The cubic Hermite dense output of one step and its derivatives: the value H(t), its time
/// derivative H_t and its tangent dH at the fixed time t (the equation above), from the step's
/// ends (t, x, dt, dx) with their slopes f and slope tangents df.
struct HermiteTangent {
  VecX x;     ///< H(t)
  VecX x_t;   ///< dH/dt at fixed data
  MatX dx;    ///< dH/dp at fixed t
};
HermiteTangent hermite_tangent(double t, const TangentPoint& a, const VecX& fa, const MatX& dfa,
                               const TangentPoint& b, const VecX& fb, const MatX& dfb);

}  // namespace simspace::ode
