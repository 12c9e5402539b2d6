#include "simspace/hste/staging_losses.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::hste {
namespace {

constexpr double k_neg_inf = -std::numeric_limits<double>::infinity();

std::string stage_key(std::size_t i, const char* field) {
  return "stages[" + std::to_string(i) + "]." + field;
}

void require(bool ok, const std::string& key, const std::string& expected) {
  if (!ok) throw InputError(key, "expected " + expected);
}

bool finite_at_least(double v, double lo) {
  return std::isfinite(v) && v >= lo;
}

void check_problem(const LossStagingProblem& p) {
  require(!p.stages.empty(), "stages", "at least one stage");
  require(p.payload_kg > 0.0 && std::isfinite(p.payload_kg), "payload_kg", "a payload > 0 kg");
  for (std::size_t i = 0; i < p.stages.size(); ++i) {
    const LossStage& s = p.stages[i];
    require(s.isp_vac_s > 0.0 && std::isfinite(s.isp_vac_s), stage_key(i, "isp_vac_s"),
            "a vacuum Isp > 0 s");
    require(s.isp_sl_s > 0.0 && s.isp_sl_s <= s.isp_vac_s, stage_key(i, "isp_sl_s"),
            "a sea-level Isp in (0, isp_vac_s]");
    require(s.structural_ratio > 0.0 && s.structural_ratio < 1.0, stage_key(i, "structural_ratio"),
            "a structural ratio ms/(ms+mp) in (0, 1)");
    require(finite_at_least(s.reference_area_m2, 0.0), stage_key(i, "reference_area_m2"),
            "an area >= 0 m^2");
    require(finite_at_least(s.drag_coefficient, 0.0), stage_key(i, "drag_coefficient"),
            "a drag coefficient >= 0");
    require(s.flow_shape > 0.0 && std::isfinite(s.flow_shape), stage_key(i, "flow_shape"),
            "a flow shape factor eta > 0");
  }
  const std::vector<LossSample>& t = p.trajectory;
  require(t.size() >= 2 && t.back().t_s > t.front().t_s, "trajectory",
          "at least two samples spanning a positive time");
  for (std::size_t k = 0; k < t.size(); ++k) {
    require(std::isfinite(t[k].t_s) && (k == 0 || t[k].t_s >= t[k - 1].t_s),
            "trajectory[" + std::to_string(k) + "].t_s", "times in non-decreasing order");
    require(t[k].cos_alpha > 0.0 && t[k].cos_alpha <= 1.0 + 1e-12,
            "trajectory[" + std::to_string(k) + "].cos_alpha",
            "cos a in (0, 1]: the thrust must point forward (eq. 49 divides by I cos a)");
    require(std::isfinite(t[k].accel_m_s2) && finite_at_least(t[k].q_over_cos_alpha_pa, 0.0) &&
                finite_at_least(t[k].pressure_ratio, 0.0) && std::isfinite(t[k].gravity_along_m_s2),
            "trajectory[" + std::to_string(k) + "]", "finite values, q >= 0 and p >= 0");
  }
}

/// The sample fields, linearly interpolated.
LossSample lerp(const LossSample& a, const LossSample& b, double t) {
  const double w = (b.t_s > a.t_s) ? (t - a.t_s) / (b.t_s - a.t_s) : 1.0;
  const auto mix = [w](double x, double y) { return x + w * (y - x); };
  return {t,
          mix(a.accel_m_s2, b.accel_m_s2),
          mix(a.q_over_cos_alpha_pa, b.q_over_cos_alpha_pa),
          mix(a.cos_alpha, b.cos_alpha),
          mix(a.pressure_ratio, b.pressure_ratio),
          mix(a.gravity_along_m_s2, b.gravity_along_m_s2)};
}

/// The trajectory at t from the right (first segment with t < its end) or from the left
/// (last segment with its start < t): at a staging (two samples at one time) the two limits
/// differ. t is clamped to the trajectory's span.
LossSample at(std::span<const LossSample> tr, double t, bool from_left) {
  if (t <= tr.front().t_s) return tr.front();
  if (t >= tr.back().t_s) return tr.back();
  const auto less = [](const LossSample& s, double v) { return s.t_s < v; };
  const auto greater = [](double v, const LossSample& s) { return v < s.t_s; };
  // Left: the segment ending at the first sample with t_k >= t. Right: the segment starting
  // at the last sample with t_k <= t.
  const std::size_t end =
      from_left
          ? static_cast<std::size_t>(std::lower_bound(tr.begin(), tr.end(), t, less) - tr.begin())
          : static_cast<std::size_t>(std::upper_bound(tr.begin(), tr.end(), t, greater) -
                                     tr.begin());
  return lerp(tr[end - 1], tr[end], t);
}

/// Calls f(sample) at t_a (from the right), every sample strictly between, and t_b (from the
/// left): the nodes of the trapezoid rule over one stage, exact for piecewise-linear data.
template <typename F>
void for_each_node(std::span<const LossSample> tr, double t_a, double t_b, F&& f) {
  f(at(tr, t_a, false));
  const auto greater = [](double v, const LossSample& s) { return v < s.t_s; };
  auto it = std::upper_bound(tr.begin(), tr.end(), t_a, greater);
  for (; it != tr.end() && it->t_s < t_b; ++it) f(*it);
  f(at(tr, t_b, true));
}

double exhaust_speed_m_s(const LossStage& s, double pressure_ratio) {
  return constants::k_g0_m_s2 * (s.isp_vac_s - (s.isp_vac_s - s.isp_sl_s) * pressure_ratio);
}

/// N_j, Q_j and the burnout values of G and J of one stage over [t_a, t_b] (eq. 50-51).
struct StageIntegrals {
  double n = 0.0;
  double q_kg_m2 = 0.0;
  double g_end = 0.0;
  double j_end = 0.0;
};

StageIntegrals stage_integrals(std::span<const LossSample> tr, const LossStage& st, double t_a,
                               double t_b) {
  StageIntegrals out;
  double n = 0.0;
  double i_ej = 0.0;  // int exp(N) J dt
  bool first = true;
  double t_prev = 0.0;
  double g_prev = 0.0;
  double ej_prev = 0.0;
  for_each_node(tr, t_a, t_b, [&](const LossSample& s) {
    const double c = exhaust_speed_m_s(st, s.pressure_ratio);
    const double g = s.accel_m_s2 / c;
    const double j = st.drag_coefficient * s.q_over_cos_alpha_pa / c;
    if (!first) {
      const double dt = s.t_s - t_prev;
      n += 0.5 * (g_prev + g) * dt;
      i_ej += 0.5 * (ej_prev + std::exp(n) * j) * dt;
    }
    first = false;
    t_prev = s.t_s;
    g_prev = g;
    ej_prev = std::exp(n) * j;
    out.g_end = g;
    out.j_end = j;
  });
  out.n = n;
  out.q_kg_m2 = std::exp(-n) * i_ej;
  return out;
}

/// Velocity gain and losses of one stage flying [t_a, t_b] from mass m_i (m(t) by eq. 50).
struct StageLosses {
  double ideal = 0.0;
  double gain = 0.0;
  double gravity = 0.0;
  double drag = 0.0;
  double steering = 0.0;
};

StageLosses stage_losses(std::span<const LossSample> tr, const LossStage& st, double t_a,
                         double t_b, double m_i_kg) {
  StageLosses out;
  double n = 0.0;
  double i_ej = 0.0;
  bool first = true;
  LossSample prev{};
  double g_prev = 0.0;
  double ej_prev = 0.0;
  StageLosses rate_prev;
  const double area = st.reference_area_m2;
  for_each_node(tr, t_a, t_b, [&](const LossSample& s) {
    const double c = exhaust_speed_m_s(st, s.pressure_ratio);
    const double g = s.accel_m_s2 / c;
    const double j = st.drag_coefficient * s.q_over_cos_alpha_pa / c;
    if (!first) {
      const double dt = s.t_s - prev.t_s;
      n += 0.5 * (g_prev + g) * dt;
      i_ej += 0.5 * (ej_prev + std::exp(n) * j) * dt;
    }
    const double m = std::exp(-n) * (m_i_kg - area * i_ej);
    // F = m a + D / cos a (definition of a); D / cos a = CD S q / cos a.
    const double drag_over_cos = st.drag_coefficient * area * s.q_over_cos_alpha_pa / m;
    StageLosses rate;
    rate.ideal = s.accel_m_s2 + drag_over_cos;
    rate.gain = s.accel_m_s2 * s.cos_alpha - s.gravity_along_m_s2;
    rate.gravity = s.gravity_along_m_s2;
    rate.drag = drag_over_cos * s.cos_alpha;
    rate.steering = rate.ideal * (1.0 - s.cos_alpha);
    if (!first) {
      const double h = 0.5 * (s.t_s - prev.t_s);
      out.ideal += h * (rate_prev.ideal + rate.ideal);
      out.gain += h * (rate_prev.gain + rate.gain);
      out.gravity += h * (rate_prev.gravity + rate.gravity);
      out.drag += h * (rate_prev.drag + rate.drag);
      out.steering += h * (rate_prev.steering + rate.steering);
    }
    first = false;
    prev = s;
    g_prev = g;
    ej_prev = std::exp(n) * j;
    rate_prev = rate;
  });
  return out;
}

/// Full staging instants: first sample, the n-1 interior ones, last sample.
std::vector<double> all_instants(std::span<const LossSample> tr, std::span<const double> inner) {
  std::vector<double> b;
  b.reserve(inner.size() + 2);
  b.push_back(tr.front().t_s);
  b.insert(b.end(), inner.begin(), inner.end());
  b.push_back(tr.back().t_s);
  return b;
}

/// ln(P_n / W_1i) for the instants b (first..last), or -inf if some stage is infeasible;
/// `bad_stage` gets the 0-based index of the first infeasible stage from the top.
double log_payload_ratio(const LossStagingProblem& p, std::span<const double> b,
                         std::size_t* bad_stage = nullptr) {
  double payload = p.payload_kg;
  double sum = 0.0;
  for (std::size_t j = p.stages.size(); j-- > 0;) {
    const LossStage& st = p.stages[j];
    const StageIntegrals in = stage_integrals(p.trajectory, st, b[j], b[j + 1]);
    const double lam = 1.0 - st.structural_ratio;
    const double r = lam / st.structural_ratio;
    const double mu_bar = std::exp(-in.n) / lam - 1.0 / r;
    if (!(mu_bar > 0.0)) {
      if (bad_stage != nullptr) *bad_stage = j;
      return k_neg_inf;
    }
    const double mu = mu_bar / (1.0 + in.q_kg_m2 * st.reference_area_m2 / (lam * payload));
    sum += std::log(mu);
    payload /= mu;
  }
  return sum;
}

void check_instants(const LossStagingProblem& p, std::span<const double> inner) {
  require(
      inner.size() + 1 == p.stages.size(), "burnout_s",
      "one staging instant per stage but the last (" + std::to_string(p.stages.size() - 1) + ")");
  double prev = p.trajectory.front().t_s;
  for (std::size_t k = 0; k < inner.size(); ++k) {
    require(std::isfinite(inner[k]) && inner[k] >= prev && inner[k] <= p.trajectory.back().t_s,
            "burnout_s[" + std::to_string(k) + "]",
            "increasing staging instants within the trajectory's span");
    prev = inner[k];
  }
}

/// Instants where int a dt reaches the fractions of sum c_j ln(1/eps_j) (vacuum c).
std::vector<double> proportional_instants(const LossStagingProblem& p) {
  const std::vector<LossSample>& tr = p.trajectory;
  std::vector<double> w(tr.size(), 0.0);
  for (std::size_t k = 1; k < tr.size(); ++k) {
    w[k] = w[k - 1] + 0.5 * (tr[k - 1].accel_m_s2 + tr[k].accel_m_s2) * (tr[k].t_s - tr[k - 1].t_s);
  }
  double capacity = 0.0;
  for (const LossStage& s : p.stages) capacity += s.isp_vac_s * std::log(1.0 / s.structural_ratio);
  std::vector<double> out;
  double cum = 0.0;
  for (std::size_t j = 0; j + 1 < p.stages.size(); ++j) {
    cum += p.stages[j].isp_vac_s * std::log(1.0 / p.stages[j].structural_ratio);
    const double target = w.back() * cum / capacity;
    std::size_t k = 1;
    while (k + 1 < w.size() && w[k] < target) ++k;
    const double dw = w[k] - w[k - 1];
    const double f = dw > 0.0 ? std::clamp((target - w[k - 1]) / dw, 0.0, 1.0) : 1.0;
    const double t = tr[k - 1].t_s + f * (tr[k].t_s - tr[k - 1].t_s);
    out.push_back(out.empty() ? t : std::max(t, out.back()));
  }
  return out;
}

/// Maximises f on [lo, hi] by golden section, never returning a point worse than x0 (which
/// is feasible). Infeasible points have f = -inf; the feasible set is an interval containing
/// x0, so when both interior points are infeasible the bracket shrinks toward x0.
template <typename F>
double golden_max(F&& f, double lo, double hi, double x0, double f0, double tol, int& evals) {
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo;
  double b = hi;
  double x1 = b - gr * (b - a);
  double x2 = a + gr * (b - a);
  double f1 = f(x1);
  double f2 = f(x2);
  evals += 2;
  double best_x = x0;
  double best_f = f0;
  const auto keep = [&](double x, double fx) {
    if (fx > best_f) {
      best_f = fx;
      best_x = x;
    }
  };
  keep(x1, f1);
  keep(x2, f2);
  while (b - a > tol) {
    if (f1 == k_neg_inf && f2 == k_neg_inf) {
      if (x0 < x1) {
        b = x1;
      } else if (x0 > x2) {
        a = x2;
      } else {
        a = x1;
        b = x2;
      }
      x1 = b - gr * (b - a);
      x2 = a + gr * (b - a);
      f1 = f(x1);
      f2 = f(x2);
      evals += 2;
    } else if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + gr * (b - a);
      f2 = f(x2);
      ++evals;
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - gr * (b - a);
      f1 = f(x1);
      ++evals;
    }
    keep(x1, f1);
    keep(x2, f2);
  }
  return best_x;
}

LossStagingResult failure(staging::StagingStatus status, std::string message) {
  LossStagingResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

std::vector<LossSample> loss_samples(std::span<const HsteSample> history) {
  require(history.size() >= 2, "trajectory", "at least two HSTE samples");
  std::vector<LossSample> out;
  out.reserve(history.size());
  for (std::size_t k = 0; k < history.size(); ++k) {
    const HsteSample& h = history[k];
    const double ca = std::cos(h.alpha_rad);
    require(ca > 0.0, "trajectory[" + std::to_string(k) + "].alpha_rad",
            "|alpha| < 90 deg (thrust forward)");
    out.push_back({h.t_s, (h.thrust_n * ca - h.drag_n) / (h.mass_kg * ca),
                   h.dynamic_pressure_pa / ca, ca, h.pressure_pa / constants::us76::k_p0_pa,
                   h.gravity_m_s2 * std::sin(h.flight_path_rad)});
  }
  return out;
}

std::vector<LossStage> loss_stages(const SizingProblem& problem) {
  std::vector<LossStage> out;
  for (const SizingStage& s : problem.stages) {
    out.push_back({s.isp_vac_s, s.isp_sl_s, s.structural_ratio, s.reference_area_m2,
                   s.drag_coefficient, 1.0});
  }
  return out;
}

LossStagingResult size_for_staging_times(const LossStagingProblem& p,
                                         std::span<const double> burnout_s) {
  check_problem(p);
  check_instants(p, burnout_s);
  const std::vector<double> b = all_instants(p.trajectory, burnout_s);
  std::size_t bad = 0;
  if (log_payload_ratio(p, b, &bad) == k_neg_inf) {
    return failure(staging::StagingStatus::infeasible_velocity,
                   "stage " + std::to_string(bad + 1) + " cannot fly its part of the trajectory (" +
                       std::to_string(b[bad]) + " s to " + std::to_string(b[bad + 1]) +
                       " s): N_j >= ln(1/eps_j), its mass ratio would reach 1/eps");
  }
  LossStagingResult r;
  r.stages.resize(p.stages.size());
  r.evaluations = 1;
  double payload = p.payload_kg;
  for (std::size_t j = p.stages.size(); j-- > 0;) {
    const LossStage& st = p.stages[j];
    const StageIntegrals in = stage_integrals(p.trajectory, st, b[j], b[j + 1]);
    const double lam = 1.0 - st.structural_ratio;
    const double rp = lam / st.structural_ratio;  // the paper's R_j: propellant / structure
    const double s_area = st.reference_area_m2;
    LossStageSizing& out = r.stages[j];
    out.ignition_s = b[j];
    out.burnout_s = b[j + 1];
    out.n_loss = in.n;
    out.q_loss_kg_m2 = in.q_kg_m2;
    out.mu_bar = std::exp(-in.n) / lam - 1.0 / rp;                                 // eq. 53
    const double mu = out.mu_bar / (1.0 + in.q_kg_m2 * s_area / (lam * payload));  // eq. 53
    const double w_i = payload / mu;
    out.g_burnout_per_s = in.g_end;
    out.j_burnout_kg_m2_s = in.j_end;
    // eq. 51: -dW/dt at burnout.
    out.burnout_mass_flow_kg_s =
        in.g_end * w_i * std::exp(-in.n) + (in.j_end - in.g_end * in.q_kg_m2) * s_area;
    // eq. 56, with (J/Q)(mu_bar - mu) written J S / (lambda W_ji) (header).
    const double denom = in.g_end * (1.0 + rp * out.mu_bar) +
                         rp * (in.j_end * s_area / (lam * w_i) - in.g_end * (out.mu_bar - mu));
    out.burn_time_eq56_s = st.flow_shape * rp * (1.0 - mu) / denom;

    staging::StageSizing& s = out.sizing;
    s.payload_fraction = mu;
    s.initial_mass_kg = w_i;
    s.stage_mass_kg = w_i - payload;
    s.propellant_kg = lam * s.stage_mass_kg;  // eq. 52 (corrected)
    s.structure_kg = s.stage_mass_kg - s.propellant_kg;
    s.mass_ratio = w_i / (w_i - s.propellant_kg);
    s.payload_ratio = s.stage_mass_kg > 0.0 ? payload / s.stage_mass_kg : 0.0;
    const StageLosses loss = stage_losses(p.trajectory, st, b[j], b[j + 1], w_i);
    s.delta_v_m_s = loss.ideal;
    out.velocity_gain_m_s = loss.gain;
    out.gravity_loss_m_s = loss.gravity;
    out.drag_loss_m_s = loss.drag;
    out.steering_loss_m_s = loss.steering;

    r.structure_mass_kg += s.structure_kg;
    r.propellant_mass_kg += s.propellant_kg;
    r.total_velocity_m_s += loss.gain;
    payload = w_i;
  }
  r.liftoff_mass_kg = payload;
  r.growth_factor = payload / p.payload_kg;
  r.payload_ratio = p.payload_kg / payload;  // eq. 54
  return r;
}

LossStagingResult optimize_staging_with_losses(const LossStagingProblem& p,
                                               std::span<const double> initial_burnout_s,
                                               const LossStagingOptions& o) {
  check_problem(p);
  require(o.relative_time_tol > 0.0 && o.relative_time_tol < 0.1, "relative_time_tol",
          "a tolerance in (0, 0.1)");
  require(o.max_cycles >= 1, "max_cycles", ">= 1");
  std::vector<double> inner(initial_burnout_s.begin(), initial_burnout_s.end());
  if (inner.empty() && p.stages.size() > 1) inner = proportional_instants(p);
  check_instants(p, inner);
  std::vector<double> b = all_instants(p.trajectory, inner);
  const std::size_t n = p.stages.size();
  int evals = 1;
  double f = log_payload_ratio(p, b);
  if (f == k_neg_inf && !initial_burnout_s.empty()) {  // try the proportional split
    const std::vector<double> alt = proportional_instants(p);
    std::vector<double> b_alt = all_instants(p.trajectory, alt);
    ++evals;
    const double f_alt = log_payload_ratio(p, b_alt);
    if (f_alt > f) {
      b = std::move(b_alt);
      f = f_alt;
    }
  }
  if (f == k_neg_inf) {
    LossStagingResult bad = size_for_staging_times(p, std::span(b).subspan(1, n - 1));
    bad.message = "no feasible velocity split found: " + bad.message;
    bad.stages.clear();
    return bad;
  }
  const double span_s = b.back() - b.front();
  const double tol_s = o.relative_time_tol * span_s;
  int cycles = 0;
  bool converged = (n == 1);
  while (!converged && cycles < o.max_cycles) {
    ++cycles;
    double moved = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const auto objective = [&](double t) {
        std::vector<double> trial = b;
        trial[k] = t;
        return log_payload_ratio(p, trial);
      };
      const double x = golden_max(objective, b[k - 1], b[k + 1], b[k], f, tol_s, evals);
      moved = std::max(moved, std::abs(x - b[k]));
      b[k] = x;
      f = log_payload_ratio(p, b);
    }
    converged = moved <= 2.0 * tol_s;
  }
  LossStagingResult r = size_for_staging_times(p, std::span(b).subspan(1, n - 1));
  r.iterations = cycles;
  r.evaluations += evals;
  if (r.status != staging::StagingStatus::optimal) return r;
  for (std::size_t j = 0; j < n; ++j) {
    if (b[j + 1] - b[j] <= 10.0 * tol_s) {
      r.status = staging::StagingStatus::stage_not_useful;
      r.message = "the optimum gives stage " + std::to_string(j + 1) +
                  " no part of the trajectory: remove it";
      return r;
    }
  }
  if (!converged) {
    r.status = staging::StagingStatus::not_converged;
    r.message =
        "the staging instants did not settle in " + std::to_string(o.max_cycles) + " cycles";
  }
  // Lambda = -d ln(P_n/W_1i) / dV_T: the cutoff moved back by h, h and 2h (one-sided
  // second-order difference), dV = (dV/dt at cutoff) dt. The other instants stay: at the
  // optimum their first-order effect vanishes.
  const double h = 1e-4 * (b[n] - b[n - 1]);
  const auto at_end = [&](double t_end) {
    std::vector<double> bb = b;
    bb[n] = t_end;
    return log_payload_ratio(p, bb);
  };
  const LossSample end = at(p.trajectory, b[n], true);
  const double v_dot = end.accel_m_s2 * end.cos_alpha - end.gravity_along_m_s2;
  const double df_dt = (3.0 * f - 4.0 * at_end(b[n] - h) + at_end(b[n] - 2.0 * h)) / (2.0 * h);
  r.multiplier_s_m = v_dot != 0.0 ? -df_dt / v_dot : 0.0;
  return r;
}

// ---- The iteration ---------------------------------------------------------------------------

HsteVehicle make_hste_vehicle(const SizingProblem& problem, const LossStagingResult& staging) {
  require(staging.stages.size() == problem.stages.size(), "staging",
          "one sized stage per sizing stage");
  staging::StagingResult sized;
  for (const LossStageSizing& s : staging.stages) sized.stages.push_back(s.sizing);
  return make_hste_vehicle(problem, sized);
}

namespace {

/// The staging instants of a flown history: the time of each change of the burning stage.
std::vector<double> flown_burnouts(std::span<const HsteSample> history) {
  std::vector<double> out;
  for (std::size_t k = 1; k < history.size(); ++k) {
    if (history[k].stage != history[k - 1].stage) out.push_back(history[k].t_s);
  }
  return out;
}

/// current + w (target - current) for propellant and structure; initial masses rebuilt from
/// the top (payload) down.
staging::StagingResult relaxed(const std::vector<staging::StageSizing>& current,
                               const std::vector<staging::StageSizing>& target, double w,
                               double payload_kg) {
  staging::StagingResult out;
  out.stages = current;
  double above = payload_kg;
  for (std::size_t j = current.size(); j-- > 0;) {
    staging::StageSizing& s = out.stages[j];
    const staging::StageSizing& t = target[j];
    s.propellant_kg += w * (t.propellant_kg - s.propellant_kg);
    s.structure_kg += w * (t.structure_kg - s.structure_kg);
    s.stage_mass_kg = s.propellant_kg + s.structure_kg;
    s.initial_mass_kg = above + s.stage_mass_kg;
    above = s.initial_mass_kg;
  }
  return out;
}

double control_change(const HsteControls& a, const HsteControls& b, double burn_s) {
  return std::max({std::abs(a.last_stage_propellant_fraction - b.last_stage_propellant_fraction),
                   std::abs(a.tan_a - b.tan_a), std::abs(a.b_per_s - b.b_per_s) * burn_s});
}

}  // namespace

namespace {

/// Flies `vehicle` with `controls` and evaluates eq. 49-56 at its flown staging instants;
/// `why` is set (and the result is not optimal) when the flight fails.
LossStagingResult evaluate_flight(const SizingProblem& problem, const env::Atmosphere* atmosphere,
                                  const HsteVehicle& vehicle, const HsteControls& controls,
                                  const LossIterationOptions& o, std::string& why) {
  const HsteModel model(vehicle, problem.earth, problem.profile, atmosphere, o.integration);
  std::vector<HsteSample> history;
  try {
    history = model.fly_sampled(controls, o.sample_step_s);
  } catch (const NumericalError& e) {
    why = std::string("the flight failed: ") + e.what();
  } catch (const env::OutOfRange& e) {
    why = std::string("the flight failed: ") + e.what();
  }
  if (!why.empty()) return {staging::StagingStatus::not_converged, why, {}};
  const LossStagingProblem lp{problem.payload_kg, loss_stages(problem), loss_samples(history)};
  LossStagingResult r = size_for_staging_times(lp, flown_burnouts(history));
  if (r.status != staging::StagingStatus::optimal) why = r.message;
  return r;
}

}  // namespace

staging::StagingProblem loss_split_problem(const SizingProblem& problem,
                                           const LossStagingResult& flown) {
  require(flown.stages.size() == problem.stages.size(), "flown",
          "one evaluated stage per sizing stage");
  staging::StagingProblem p{problem.payload_kg, flown.total_velocity_m_s, {}};
  for (std::size_t j = 0; j < flown.stages.size(); ++j) {
    const LossStageSizing& s = flown.stages[j];
    const double ln_r = std::log(s.sizing.mass_ratio);
    require(s.velocity_gain_m_s > 0.0 && ln_r > 0.0, "flown.stages[" + std::to_string(j) + "]",
            "a stage that gains speed");
    p.stages.push_back({s.velocity_gain_m_s / ln_r, problem.stages[j].structural_ratio});
  }
  return p;
}

LossIterationResult size_with_losses(const SizingProblem& problem,
                                     const env::Atmosphere* atmosphere,
                                     const LossIterationOptions& o) {
  require(o.sample_step_s > 0.0 && std::isfinite(o.sample_step_s), "sample_step_s",
          "a sample step > 0 s");
  require(o.mass_tol_kg > 0.0, "mass_tol_kg", "a mass tolerance > 0 kg");
  require(o.control_tol > 0.0, "control_tol", "a control tolerance > 0");
  require(o.max_iterations >= 1, "max_iterations", ">= 1");
  require(o.relaxation > 0.0 && o.relaxation <= 1.0, "relaxation", "a factor in (0, 1]");
  LossIterationResult res;
  res.level1 = size_by_discrete_descent(problem, atmosphere, o.newton, o.integration);
  if (!res.level1.trajectory.converged) {
    res.message = "level 1 found no vehicle to start from: " + res.level1.message;
    return res;
  }
  res.vehicle = res.level1.vehicle;
  res.trajectory = res.level1.trajectory;
  std::vector<staging::StageSizing> current = res.level1.staging.stages;  // the vehicle flown
  const auto fail = [&](int it, const std::string& why) {
    res.message = "iteration " + std::to_string(it) + ": " + why;
    return res;
  };
  for (int it = 1; it <= o.max_iterations; ++it) {
    std::string why;
    res.staging =
        evaluate_flight(problem, atmosphere, res.vehicle, res.trajectory.controls, o, why);
    if (!why.empty()) return fail(it, why);
    res.split = staging::min_liftoff_mass_staging(loss_split_problem(problem, res.staging));
    if (res.split.status != staging::StagingStatus::optimal) return fail(it, res.split.message);
    const staging::StagingResult next_sizing =
        relaxed(current, res.split.stages, o.relaxation, problem.payload_kg);
    HsteVehicle next = make_hste_vehicle(problem, next_sizing);
    HsteNewtonResult flown;
    try {
      const HsteModel resized(next, problem.earth, problem.profile, atmosphere, o.integration);
      flown = solve_end_conditions(resized, problem.target, res.trajectory.controls, o.newton);
    } catch (const InputError& e) {
      return fail(it, std::string("the re-sized vehicle is rejected: ") + e.what());
    }
    LossIteration rec;
    rec.iteration = it;
    rec.liftoff_mass_kg = res.split.liftoff_mass_kg;
    rec.payload_ratio = problem.payload_kg / res.split.liftoff_mass_kg;
    rec.controls = flown.controls;
    rec.newton_converged = flown.converged;
    for (std::size_t j = 0; j < res.split.stages.size(); ++j) {
      const double m = res.split.stages[j].stage_mass_kg;
      rec.stage_mass_kg.push_back(m);
      rec.mass_change_kg = std::max(rec.mass_change_kg, std::abs(m - current[j].stage_mass_kg));
    }
    const HsteStage& last = next.stages.back();
    rec.control_change = control_change(flown.controls, res.trajectory.controls,
                                        last.propellant_kg / last.mass_flow_kg_s);
    res.history.push_back(rec);
    res.vehicle = std::move(next);
    res.trajectory = std::move(flown);
    current = next_sizing.stages;
    if (!rec.newton_converged) {
      return fail(it, "Newton-Raphson failed on the re-sized vehicle: " + res.trajectory.message);
    }
    if (rec.mass_change_kg < o.mass_tol_kg && rec.control_change < o.control_tol) {
      std::string why_final;
      res.staging =
          evaluate_flight(problem, atmosphere, res.vehicle, res.trajectory.controls, o, why_final);
      if (!why_final.empty()) return fail(it, why_final);
      res.converged = true;
      return res;
    }
  }
  res.message = "stage masses and controls did not settle in " + std::to_string(o.max_iterations) +
                " iterations";
  return res;
}

}  // namespace simspace::hste
