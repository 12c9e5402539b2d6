#include "simspace/staging/staging.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/math/root_finding.hpp"

namespace simspace::staging {
namespace {

std::string stage_key(std::size_t i, const char* field) {
  return "stages[" + std::to_string(i) + "]." + field;
}

void check_stages(std::span<const StageSpec> stages) {
  if (stages.empty()) {
    throw InputError("stages", "expected at least one stage");
  }
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StageSpec& s = stages[i];
    if (!(s.exhaust_speed_m_s > 0.0) || !std::isfinite(s.exhaust_speed_m_s)) {
      throw InputError(
          stage_key(i, "exhaust_speed_m_s"),
          "expected a finite exhaust speed > 0 m/s, got " + std::to_string(s.exhaust_speed_m_s));
    }
    if (!(s.structural_ratio > 0.0 && s.structural_ratio < 1.0)) {
      throw InputError(stage_key(i, "structural_ratio"),
                       "expected a structural ratio ms/(ms+mp) in (0, 1), got " +
                           std::to_string(s.structural_ratio));
    }
  }
}

void check_positive(double value, const char* key, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(
        key, std::string("expected a finite ") + what + " > 0, got " + std::to_string(value));
  }
}

void check_problem(const StagingProblem& problem) {
  check_stages(problem.stages);
  check_positive(problem.payload_kg, "payload_kg", "payload mass [kg]");
  check_positive(problem.ideal_velocity_m_s, "ideal_velocity_m_s", "ideal velocity [m/s]");
}

StagingResult failure(StagingStatus status, std::string message, double v_max_m_s) {
  StagingResult r;
  r.status = status;
  r.message = std::move(message);
  r.max_ideal_velocity_m_s = v_max_m_s;
  return r;
}

/// Growth factor a_i = 1/pi_i of a stage at mass ratio R (1 <= R < 1/eps).
double stage_growth(double mass_ratio, double eps) {
  return mass_ratio * (1.0 - eps) / (1.0 - eps * mass_ratio);
}

/// Total structure mass [kg] and its gradient with respect to x_i = ln R_i (see header).
double structure_and_gradient(double payload_kg, std::span<const StageSpec> stages,
                              const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
  const std::size_t n = stages.size();
  Eigen::VectorXd a(static_cast<Eigen::Index>(n));
  Eigen::VectorXd dlna(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double eps = stages[i].structural_ratio;
    const double r = std::exp(x(k));
    a(k) = stage_growth(r, eps);
    dlna(k) = 1.0 / (1.0 - eps * r);
  }
  // above(i) = prod_{j>i} a_j; term(i) = eps_i (a_i - 1) above(i).
  Eigen::VectorXd above(static_cast<Eigen::Index>(n));
  double prod = 1.0;
  for (std::size_t i = n; i-- > 0;) {
    above(static_cast<Eigen::Index>(i)) = prod;
    prod *= a(static_cast<Eigen::Index>(i));
  }
  grad.resize(static_cast<Eigen::Index>(n));
  double total = 0.0;
  double lower_terms = 0.0;  // sum_{i<k} term(i)
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double eps = stages[i].structural_ratio;
    grad(k) = payload_kg * dlna(k) * (eps * a(k) * above(k) + lower_terms);
    const double term = eps * (a(k) - 1.0) * above(k);
    lower_terms += term;
    total += term;
  }
  return payload_kg * total;
}

bool feasible(std::span<const StageSpec> stages, const Eigen::VectorXd& x) {
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const double xi = x(static_cast<Eigen::Index>(i));
    if (!(xi >= 0.0) || !(xi < -std::log(stages[i].structural_ratio))) return false;
  }
  return true;
}

/// The full x = ln R from the n-1 free components y and the velocity constraint.
Eigen::VectorXd full_x(std::span<const StageSpec> stages, double v_m_s, const Eigen::VectorXd& y) {
  const auto n = static_cast<Eigen::Index>(stages.size());
  Eigen::VectorXd x(n);
  double used = 0.0;
  for (Eigen::Index k = 0; k < n - 1; ++k) {
    x(k) = y(k);
    used += stages[static_cast<std::size_t>(k)].exhaust_speed_m_s * y(k);
  }
  x(n - 1) = (v_m_s - used) / stages.back().exhaust_speed_m_s;
  return x;
}

/// Structure mass and reduced gradient r_k = g_k - (c_k / c_n) g_n on the constraint.
double reduced(double payload_kg, std::span<const StageSpec> stages, double v_m_s,
               const Eigen::VectorXd& y, Eigen::VectorXd& r, double* mu = nullptr) {
  const Eigen::VectorXd x = full_x(stages, v_m_s, y);
  Eigen::VectorXd g;
  const double s = structure_and_gradient(payload_kg, stages, x, g);
  const Eigen::Index n = x.size();
  const double cn = stages.back().exhaust_speed_m_s;
  r.resize(n - 1);
  for (Eigen::Index k = 0; k < n - 1; ++k) {
    r(k) = g(k) - stages[static_cast<std::size_t>(k)].exhaust_speed_m_s / cn * g(n - 1);
  }
  if (mu != nullptr) *mu = g(n - 1) / cn;
  return s;
}

StagingResult size_from_log_ratios(double payload_kg, std::span<const StageSpec> stages,
                                   const Eigen::VectorXd& x) {
  std::vector<double> dv(stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) {
    dv[i] = stages[i].exhaust_speed_m_s * x(static_cast<Eigen::Index>(i));
  }
  return size_for_velocity_split(payload_kg, dv, stages);
}

}  // namespace

double max_ideal_velocity_m_s(std::span<const StageSpec> stages) {
  check_stages(stages);
  double v = 0.0;
  for (const StageSpec& s : stages) v += s.exhaust_speed_m_s * std::log(1.0 / s.structural_ratio);
  return v;
}

StagingResult size_for_velocity_split(double payload_kg, std::span<const double> delta_v_m_s,
                                      std::span<const StageSpec> stages) {
  const double v_max = max_ideal_velocity_m_s(stages);
  check_positive(payload_kg, "payload_kg", "payload mass [kg]");
  if (delta_v_m_s.size() != stages.size()) {
    throw InputError("delta_v_m_s", "expected one velocity increment per stage (" +
                                        std::to_string(stages.size()) + "), got " +
                                        std::to_string(delta_v_m_s.size()));
  }
  StagingResult r;
  r.max_ideal_velocity_m_s = v_max;
  r.stages.resize(stages.size());
  double above_kg = payload_kg;  // m0_{i+1}
  for (std::size_t i = stages.size(); i-- > 0;) {
    const double dv = delta_v_m_s[i];
    if (!(dv >= 0.0) || !std::isfinite(dv)) {
      throw InputError("delta_v_m_s[" + std::to_string(i) + "]",
                       "expected a finite velocity increment >= 0 m/s, got " + std::to_string(dv));
    }
    const double eps = stages[i].structural_ratio;
    const double mass_ratio = std::exp(dv / stages[i].exhaust_speed_m_s);
    if (eps * mass_ratio >= 1.0) {
      return failure(StagingStatus::infeasible_velocity,
                     "stage " + std::to_string(i + 1) + " cannot give " + std::to_string(dv) +
                         " m/s: its mass ratio would reach 1/eps = " + std::to_string(1.0 / eps),
                     v_max);
    }
    const double pi = (1.0 / mass_ratio - eps) / (1.0 - eps);
    StageSizing& s = r.stages[i];
    s.delta_v_m_s = dv;
    s.mass_ratio = mass_ratio;
    s.payload_fraction = pi;
    s.initial_mass_kg = above_kg / pi;
    s.stage_mass_kg = s.initial_mass_kg - above_kg;
    s.payload_ratio = above_kg / s.stage_mass_kg;
    s.propellant_kg = s.initial_mass_kg * (1.0 - 1.0 / mass_ratio);
    s.structure_kg = s.stage_mass_kg - s.propellant_kg;
    r.structure_mass_kg += s.structure_kg;
    r.propellant_mass_kg += s.propellant_kg;
    above_kg = s.initial_mass_kg;
  }
  r.liftoff_mass_kg = above_kg;
  r.growth_factor = above_kg / payload_kg;
  return r;
}

StagingResult min_liftoff_mass_staging(const StagingProblem& problem) {
  check_problem(problem);
  const std::span<const StageSpec> stages = problem.stages;
  const double v = problem.ideal_velocity_m_s;
  const double v_max = max_ideal_velocity_m_s(stages);
  if (v >= v_max) {
    return failure(StagingStatus::infeasible_velocity,
                   "ideal velocity " + std::to_string(v) + " m/s is not below the vehicle's " +
                       "zero-payload limit sum c_i ln(1/eps_i) = " + std::to_string(v_max) + " m/s",
                   v_max);
  }
  // Residual of the velocity constraint along the family R_i(p) = (c_i - p) / (eps_i c_i).
  const auto residual = [&](double p) {
    double sum = 0.0;
    for (const StageSpec& s : stages) {
      const double c = s.exhaust_speed_m_s;
      sum += c * std::log((c - p) / (s.structural_ratio * c));
    }
    return sum - v;
  };
  // R_i >= 1 needs p <= c_i (1 - eps_i); beyond the smallest such p a stage is useless.
  std::size_t weakest = 0;
  double p_useful = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const double p_i = stages[i].exhaust_speed_m_s * (1.0 - stages[i].structural_ratio);
    if (p_i < p_useful) {
      p_useful = p_i;
      weakest = i;
    }
  }
  if (residual(p_useful) > 0.0) {
    return failure(StagingStatus::stage_not_useful,
                   "the optimum gives stage " + std::to_string(weakest + 1) +
                       " a mass ratio below 1 (negative propellant): remove it",
                   v_max);
  }
  const double c_min = std::min_element(stages.begin(), stages.end(), [](auto& l, auto& r) {
                         return l.exhaust_speed_m_s < r.exhaust_speed_m_s;
                       })->exhaust_speed_m_s;
  const math::RootResult root = math::brent(residual, 0.0, p_useful, 1e-12 * c_min, 200);
  std::vector<double> dv(stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const double c = stages[i].exhaust_speed_m_s;
    dv[i] = std::max(0.0, c * std::log((c - root.x) / (stages[i].structural_ratio * c)));
  }
  StagingResult r = size_for_velocity_split(problem.payload_kg, dv, stages);
  r.multiplier = root.x;
  r.iterations = root.iterations;
  if (!root.converged) {
    r.status = StagingStatus::not_converged;
    r.message = "Brent's method did not converge on the multiplier";
  }
  return r;
}

StagingResult min_structure_mass_staging(const StagingProblem& problem) {
  StagingResult start = min_liftoff_mass_staging(problem);
  if (start.status != StagingStatus::optimal) return start;
  const std::span<const StageSpec> stages = problem.stages;
  const double v = problem.ideal_velocity_m_s;
  const double payload = problem.payload_kg;
  const auto n = static_cast<Eigen::Index>(stages.size());

  Eigen::VectorXd y(n - 1);
  for (Eigen::Index k = 0; k < n - 1; ++k) {
    y(k) = std::log(start.stages[static_cast<std::size_t>(k)].mass_ratio);
  }
  // Finite-difference step on ln R for the Hessian of the analytic gradient: central
  // differences, truncation ~ h^2 ~ 1e-10 of the curvature, roundoff ~ 1e-16 / h.
  constexpr double k_fd_step = 1e-5;
  constexpr double k_armijo = 1e-4;
  constexpr int k_max_newton = 100;
  constexpr int k_max_halvings = 60;

  Eigen::VectorXd r;
  double mu = 0.0;
  double s = reduced(payload, stages, v, y, r, &mu);
  const double grad_tol = 1e-10 * s;  // kg per unit ln R: far below a kilogram
  int iter = 0;
  bool converged = (n == 1) || r.lpNorm<Eigen::Infinity>() <= grad_tol;
  std::string why;
  while (!converged && iter < k_max_newton) {
    ++iter;
    Eigen::MatrixXd h(n - 1, n - 1);
    for (Eigen::Index j = 0; j < n - 1; ++j) {
      Eigen::VectorXd yp = y;
      Eigen::VectorXd ym = y;
      yp(j) += k_fd_step;
      ym(j) -= k_fd_step;
      Eigen::VectorXd rp;
      Eigen::VectorXd rm;
      reduced(payload, stages, v, yp, rp);
      reduced(payload, stages, v, ym, rm);
      h.col(j) = (rp - rm) / (2.0 * k_fd_step);
    }
    h = 0.5 * (h + h.transpose()).eval();
    const Eigen::LLT<Eigen::MatrixXd> llt(h);
    Eigen::VectorXd d =
        (llt.info() == Eigen::Success) ? Eigen::VectorXd(llt.solve(-r)) : Eigen::VectorXd(-r / s);
    if (d.dot(r) >= 0.0) d = -r / s;  // not a descent direction: steepest descent
    double t = 1.0;
    bool accepted = false;
    for (int half = 0; half < k_max_halvings; ++half, t *= 0.5) {
      const Eigen::VectorXd y_try = y + t * d;
      if (!feasible(stages, full_x(stages, v, y_try))) continue;
      Eigen::VectorXd r_try;
      double mu_try = 0.0;
      const double s_try = reduced(payload, stages, v, y_try, r_try, &mu_try);
      if (s_try <= s + k_armijo * t * r.dot(d)) {
        y = y_try;
        r = r_try;
        s = s_try;
        mu = mu_try;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      why = "line search failed: the minimum is on the boundary 1 <= R_i < 1/eps_i";
      break;
    }
    converged = r.lpNorm<Eigen::Infinity>() <= grad_tol;
  }
  StagingResult result = size_from_log_ratios(payload, stages, full_x(stages, v, y));
  result.multiplier = mu;
  result.iterations = iter;
  if (!converged) {
    result.status = StagingStatus::not_converged;
    result.message = why.empty() ? "Newton did not converge in 100 steps" : why;
  }
  return result;
}

}  // namespace simspace::staging
