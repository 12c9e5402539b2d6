#include "simspace/guidance/explicit_guidance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Dense>

#include "simspace/core/error.hpp"

namespace simspace::guidance {
namespace {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

/// Time scale of the unknowns: z = (lambda, lambda_dot tau, t_go / tau) [s].
constexpr double k_tau_s = 100.0;
/// The unit of each residual (the tolerance multiplies them): altitude [m], speed [m/s],
/// flight-path angle [rad], out-of-plane position [m], out-of-plane speed [m/s],
/// transversality and normalisation [-].
constexpr double k_unit_altitude_m = 1.0;
constexpr double k_unit_speed_m_s = 1e-3;
constexpr double k_unit_angle_rad = 1e-6;
constexpr double k_unit_plane_m = 1.0;
/// Forward-difference step of the Jacobian, in z.
constexpr double k_jacobian_step = 1e-7;
/// The predictor flies at most this fraction of the time to empty m / mdot (a finite mass).
constexpr double k_max_mass_fraction_burnt = 0.999;
constexpr double k_inf = std::numeric_limits<double>::infinity();

flow::SteeringProgram program_of(const Vec7& z, double t_s) {
  flow::SteeringProgram p;
  p.valid = true;
  p.t_ref_s = t_s;
  p.lambda = z.head<3>();
  p.lambda_dot_per_s = z.segment<3>(3) / k_tau_s;
  return p;
}

Vec7 unknowns_of(const flow::SteeringProgram& p, double t_s, double t_go_s) {
  Vec7 z;
  // The program moved to t_s: the same direction law, referred to the new time.
  const Vec3 lambda = p.primer(t_s);
  const double n = lambda.norm();
  z.head<3>() = lambda / n;
  z.segment<3>(3) = p.lambda_dot_per_s / n * k_tau_s;
  z[6] = t_go_s / k_tau_s;
  return z;
}

}  // namespace

Vec3 VerticalReference::up_at(const Vec3& r_m) const {
  return kind == Kind::flat ? up : Vec3(r_m.normalized());
}

double VerticalReference::altitude_m(const Vec3& r_m) const {
  return kind == Kind::flat ? (r_m - origin_m).dot(up) : r_m.norm() - radius_m;
}

/// One solve's fixed data: the residual of the insertion equations at z.
struct ExplicitGuidance::Problem {
  const ExplicitGuidance& guidance;
  const PoweredState& now;
  const BurnModel& burn;
  int steps = 4;
  mutable int predictions = 0;

  Vec7 residual(const Vec7& z) const {
    const flow::SteeringProgram p = program_of(z, now.t_s);
    ++predictions;
    const double t_go_s = z[6] * k_tau_s;
    const PoweredState f = guidance.predict(now, burn, p, t_go_s, steps);
    Vec7 e;
    manifold(f, e);
    transversality(f, p.lambda_dot_per_s, p.primer(now.t_s + t_go_s), e);
    e[6] = (z.head<3>().norm() - 1.0) / k_unit_angle_rad;
    return e;
  }

  /// e[0..3] (state: e[0..4]): the target manifold's equations at the cut-off state f.
  void manifold(const PoweredState& f, Vec7& e) const {
    const InsertionTarget& tg = guidance.target_;
    const VerticalReference& ref = guidance.reference_;
    const double speed = f.v_m_s.norm();
    const double r = f.r_m.norm();
    const Vec3 plane_point =
        ref.kind == VerticalReference::Kind::flat ? ref.origin_m : Vec3::Zero();
    const double out_of_plane_m = (f.r_m - plane_point).dot(tg.plane_normal) / k_unit_plane_m;
    const double out_of_plane_m_s = f.v_m_s.dot(tg.plane_normal) / k_unit_speed_m_s;
    if (tg.kind == InsertionTarget::Kind::state) {
      const Vec3 up = ref.up_at(f.r_m);
      const double gamma = std::asin(std::clamp(up.dot(f.v_m_s) / speed, -1.0, 1.0));
      e[0] = (ref.altitude_m(f.r_m) - tg.altitude_m) / k_unit_altitude_m;
      e[1] = (speed - tg.speed_m_s) / k_unit_speed_m_s;
      e[2] = (gamma - tg.flight_path_rad) / k_unit_angle_rad;
      e[3] = out_of_plane_m;
      e[4] = out_of_plane_m_s;
      return;
    }
    // dE = v dv: an energy error of |v| * 1 mm/s counts as 1 mm/s of speed; likewise
    // |r| * 1 mm/s for the angular momentum and r . v.
    const double energy = 0.5 * speed * speed - tg.mu_m3_s2 / r;
    e[0] = (energy - tg.energy_j_kg) / (speed * k_unit_speed_m_s);
    e[1] = tg.kind == InsertionTarget::Kind::orbit
               ? (f.r_m.cross(f.v_m_s).norm() - tg.angular_momentum_m2_s) / (r * k_unit_speed_m_s)
               : f.r_m.dot(f.v_m_s) / (r * k_unit_speed_m_s);
    e[2] = out_of_plane_m;
    e[3] = out_of_plane_m_s;
  }

  /// The transversality conditions lambda_dot . dr - p_f . dv = 0 of the manifold's tangent
  /// directions (one for a state target, in e[5]; two for the others, in e[4] and e[5]), each
  /// divided by its scale so that 1 is a microradian of primer direction.
  void transversality(const PoweredState& f, const Vec3& lambda_dot, const Vec3& p_f,
                      Vec7& e) const {
    const InsertionTarget& tg = guidance.target_;
    const VerticalReference& ref = guidance.reference_;
    const Vec3& n = tg.plane_normal;
    const double speed = f.v_m_s.norm();
    const double r = f.r_m.norm();
    // The rotation about n: (n x r, n x v), of size |v| in the velocity and r / tau in position.
    const double rotation =
        (lambda_dot.dot(n.cross(f.r_m)) - p_f.dot(n.cross(f.v_m_s))) / speed / k_unit_angle_rad;
    if (tg.kind == InsertionTarget::Kind::state) {
      e[5] = ref.kind == VerticalReference::Kind::flat
                 ? lambda_dot.dot(n.cross(ref.up).normalized()) * k_tau_s / k_unit_angle_rad
                 : rotation;
      return;
    }
    e[5] = rotation;
    if (tg.kind == InsertionTarget::Kind::orbit) {
      const Vec3 g = -tg.mu_m3_s2 / (r * r * r) * f.r_m;  // the two-body flow (v, g)
      e[4] = (lambda_dot.dot(f.v_m_s) - p_f.dot(g)) / g.norm() / k_unit_angle_rad;
    } else {
      const double dv_per_dr = tg.mu_m3_s2 / (r * r * speed);  // at constant energy
      e[4] = (lambda_dot.dot(f.r_m) / r + dv_per_dr * p_f.dot(f.v_m_s) / speed) * k_tau_s /
             k_unit_angle_rad;
    }
  }

  Mat7 jacobian(const Vec7& z, const Vec7& e) const {
    Mat7 j;
    for (int k = 0; k < 7; ++k) {
      Vec7 zk = z;
      zk[k] += k_jacobian_step;
      j.col(k) = (residual(zk) - e) / k_jacobian_step;
    }
    return j;
  }
};

ExplicitGuidance::ExplicitGuidance(InsertionTarget target, VerticalReference reference,
                                   std::shared_ptr<const env::Gravity> gravity,
                                   ExplicitGuidanceOptions options)
    : target_(std::move(target)),
      reference_(std::move(reference)),
      gravity_(std::move(gravity)),
      options_(options) {
  if (!gravity_) throw InputError("explicit.gravity", "a gravity model is required");
  using K = InsertionTarget::Kind;
  if (target_.kind == K::state && !(target_.speed_m_s > 0.0 && std::isfinite(target_.speed_m_s))) {
    throw InputError("explicit.target.speed", "the target speed must be finite and > 0");
  }
  if (target_.kind == K::state &&
      !(std::isfinite(target_.altitude_m) && std::isfinite(target_.flight_path_rad))) {
    throw InputError("explicit.target", "the target altitude and angle must be finite");
  }
  if (target_.kind != K::state && !(target_.energy_j_kg < 0.0 && target_.mu_m3_s2 > 0.0)) {
    throw InputError("explicit.target", "an orbit target needs mu > 0 and a closed orbit");
  }
  if (target_.kind == K::orbit && !(target_.angular_momentum_m2_s > 0.0)) {
    throw InputError("explicit.target", "an orbit target needs an angular momentum > 0");
  }
  if (!(std::abs(target_.plane_normal.norm() - 1.0) < 1e-9)) {
    throw InputError("explicit.target.plane_normal", "the plane normal must be a unit vector");
  }
  if (!(options_.predictor_step_s > 0.0) || options_.max_iterations < 1 ||
      !(options_.tolerance > 0.0)) {
    throw InputError("explicit.options",
                     "predictor_step > 0, max_iterations >= 1 and tolerance > 0 are required");
  }
}

double BurnModel::fixed_s() const {
  if (later.empty()) return 0.0;
  double t = max_burn_s;
  for (std::size_t k = 0; k < later.size(); ++k) {
    t += later[k].coast_s + (k + 1 < later.size() ? later[k].max_burn_s : 0.0);
  }
  return t;
}

double BurnModel::longest_s() const {
  return later.empty() ? max_burn_s : fixed_s() + later.back().max_burn_s;
}

double BurnModel::free_burn_mass_kg(double mass_kg) const {
  if (later.empty()) return mass_kg;
  double m = mass_kg - mass_flow_kg_s * max_burn_s;
  for (std::size_t k = 0; k < later.size(); ++k) {
    m -= later[k].dropped_kg;
    if (k + 1 < later.size()) m -= later[k].mass_flow_kg_s * later[k].max_burn_s;
  }
  return m;
}

namespace {

/// One arc of a prediction: constant thrust and mass flow (zero for a coast) from `mass_kg`.
struct Arc {
  double duration_s, thrust_N, mass_flow_kg_s, mass_kg;
  int steps;
};

int steps_over(double duration_s, double step_s) {
  return std::max(1, static_cast<int>(std::ceil(duration_s / step_s)));
}

/// The arcs of a burn of t_go from `mass_kg`: the current burn, then each later coast and
/// burn, cut at t_go (a t_go shorter than fixed_s() ends inside an earlier arc).
std::vector<Arc> arcs_of(const BurnModel& burn, double mass_kg, double t_go_s, int free_steps,
                         double step_s) {
  if (burn.later.empty()) {
    return {{t_go_s, burn.thrust_N, burn.mass_flow_kg_s, mass_kg, free_steps}};
  }
  std::vector<Arc> arcs{{burn.max_burn_s, burn.thrust_N, burn.mass_flow_kg_s, mass_kg, 0}};
  double m = mass_kg - burn.mass_flow_kg_s * burn.max_burn_s;
  for (std::size_t k = 0; k < burn.later.size(); ++k) {
    const LaterBurn& b = burn.later[k];
    if (b.coast_s > 0.0) arcs.push_back({b.coast_s, 0.0, 0.0, m, 0});
    m -= b.dropped_kg;
    const bool last = k + 1 == burn.later.size();
    arcs.push_back({last ? t_go_s - burn.fixed_s() : b.max_burn_s, b.thrust_N, b.mass_flow_kg_s,
                    m, last ? free_steps : 0});
    m -= b.mass_flow_kg_s * b.max_burn_s;
  }
  // Cut at t_go; the arcs before the free one keep the step count of their whole duration,
  // which does not change within a solve.
  double t = 0.0;
  std::vector<Arc> cut;
  for (Arc a : arcs) {
    if (a.steps == 0) a.steps = steps_over(a.duration_s, step_s);
    a.duration_s = std::min(a.duration_s, t_go_s - t);
    if (a.duration_s <= 0.0) break;
    t += a.duration_s;
    cut.push_back(a);
  }
  return cut;
}

}  // namespace

int ExplicitGuidance::free_burn_steps(const BurnModel& burn, double t_go_s) const {
  return std::max(4, static_cast<int>(std::ceil((t_go_s - burn.fixed_s()) /
                                                options_.predictor_step_s)));
}

PoweredState ExplicitGuidance::predict(const PoweredState& now, const BurnModel& burn,
                                       const flow::SteeringProgram& program, double t_go_s,
                                       int steps) const {
  Vec3 r = now.r_m;
  Vec3 v = now.v_m_s;
  double t_start = now.t_s;
  double mass_end_kg = now.mass_kg;
  for (const Arc& arc : arcs_of(burn, now.mass_kg, t_go_s, steps, options_.predictor_step_s)) {
    const auto accel = [&](double tau, const Vec3& r_m) {
      const Vec3 g = gravity_->acceleration(r_m);
      if (arc.thrust_N == 0.0) return g;
      const double m = arc.mass_kg - arc.mass_flow_kg_s * tau;
      return Vec3(g + program.direction(t_start + tau) * (arc.thrust_N / m));
    };
    const double h = arc.duration_s / arc.steps;
    for (int k = 0; k < arc.steps; ++k) {
      const double tau = k * h;
      const Vec3 a1 = accel(tau, r);
      const Vec3 r2 = r + 0.5 * h * v;
      const Vec3 v2 = v + 0.5 * h * a1;
      const Vec3 a2 = accel(tau + 0.5 * h, r2);
      const Vec3 r3 = r + 0.5 * h * v2;
      const Vec3 v3 = v + 0.5 * h * a2;
      const Vec3 a3 = accel(tau + 0.5 * h, r3);
      const Vec3 r4 = r + h * v3;
      const Vec3 v4 = v + h * a3;
      const Vec3 a4 = accel(tau + h, r4);
      r += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
      v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
    t_start += arc.duration_s;
    mass_end_kg = arc.mass_kg - arc.mass_flow_kg_s * arc.duration_s;
  }
  return {now.t_s + t_go_s, r, v, mass_end_kg};
}

namespace {

/// The target's state nearest radius r: the radius it passes (r clamped into [perigee,
/// apogee] on an orbit target; r itself otherwise), its speed and flight-path angle there
/// (a state target's own; the orbit's on its ascending branch; gamma = 0 on an apsis target).
struct NearState {
  double radius_m, speed_m_s, flight_path_rad;
};

NearState state_near(const InsertionTarget& tg, double r_m) {
  if (tg.kind == InsertionTarget::Kind::state) return {r_m, tg.speed_m_s, tg.flight_path_rad};
  const double a = -tg.mu_m3_s2 / (2.0 * tg.energy_j_kg);
  if (tg.kind == InsertionTarget::Kind::apsis) {
    return {r_m, std::sqrt(tg.mu_m3_s2 * std::max(2.0 / r_m - 1.0 / a, 0.0)), 0.0};
  }
  const double h = tg.angular_momentum_m2_s;
  const double e = std::sqrt(std::max(0.0, 1.0 - h * h / (tg.mu_m3_s2 * a)));
  const double r = std::clamp(r_m, a * (1.0 - e), a * (1.0 + e));
  const double v = std::sqrt(tg.mu_m3_s2 * (2.0 / r - 1.0 / a));
  return {r, v, std::acos(std::clamp(h / (r * v), -1.0, 1.0))};
}

/// The time to gain `dv_m_s` by the rocket equation, burn after burn from `mass_kg` (each
/// burn but the free one to its fixed duration, with the coasts between).
double rocket_time_s(const BurnModel& burn, double mass_kg, double dv_m_s) {
  double t = 0.0;
  double m = mass_kg;
  for (std::size_t k = 0; k <= burn.later.size(); ++k) {
    const bool current = k == 0;
    const double thrust = current ? burn.thrust_N : burn.later[k - 1].thrust_N;
    const double flow = current ? burn.mass_flow_kg_s : burn.later[k - 1].mass_flow_kg_s;
    const double duration = current ? burn.max_burn_s : burn.later[k - 1].max_burn_s;
    if (!current) {
      t += burn.later[k - 1].coast_s;
      m -= burn.later[k - 1].dropped_kg;
    }
    const double ve = thrust / flow;
    const bool free = k == burn.later.size();
    const double dv_full = free ? k_inf : ve * std::log(m / (m - flow * duration));
    if (dv_m_s <= dv_full) return t + m / flow * (1.0 - std::exp(-dv_m_s / ve));
    dv_m_s -= dv_full;
    t += duration;
    m -= flow * duration;
  }
  return t;
}

/// The first guess: thrust along the velocity still to be gained, gravity's share included,
/// for the rocket-equation time of that velocity (two passes).
Vec7 first_guess(const InsertionTarget& tg, const VerticalReference& ref, const env::Gravity& g,
                 const PoweredState& now, const BurnModel& burn) {
  const Vec3 up = ref.up_at(now.r_m);
  const Vec3 downrange = tg.plane_normal.cross(up).normalized();
  const NearState near = state_near(tg, now.r_m.norm());
  const Vec3 v_target = near.speed_m_s * (std::cos(near.flight_path_rad) * downrange +
                                          std::sin(near.flight_path_rad) * up);
  // Gravity less the centrifugal relief of the horizontal speed (radial reference).
  Vec3 g_net = g.acceleration(now.r_m);
  if (ref.kind == VerticalReference::Kind::radial) {
    const double v_h = std::max(v_target.dot(downrange), now.v_m_s.dot(downrange));
    g_net += up * (v_h * v_h / now.r_m.norm());
  }
  double t_go = 0.0;
  Vec3 v_go = v_target - now.v_m_s;
  for (int pass = 0; pass < 2; ++pass) {
    v_go = v_target - now.v_m_s - g_net * t_go;
    t_go = rocket_time_s(burn, now.mass_kg, v_go.norm());
  }
  Vec7 z;
  z.head<3>() = v_go.normalized();
  z.segment<3>(3).setZero();
  z[6] = std::max(t_go, 1.0) / k_tau_s;
  return z;
}

/// What residual k of the insertion equations is, for messages.
const char* residual_name(InsertionTarget::Kind kind, int k) {
  using K = InsertionTarget::Kind;
  static constexpr std::array<const char*, 7> state{
      "altitude",        "speed",         "flight-path angle", "plane (position)",
      "plane (velocity)", "transversality", "primer normalisation"};
  static constexpr std::array<const char*, 7> orbit{
      "energy",         "angular momentum", "plane (position)", "plane (velocity)",
      "transversality along the orbit", "transversality about the orbit normal",
      "primer normalisation"};
  if (kind == K::state) return state.at(static_cast<std::size_t>(k));
  if (kind == K::apsis && k == 1) return "apsis condition (r . v = 0)";
  if (kind == K::apsis && k == 4) return "transversality along the apsis radius";
  return orbit.at(static_cast<std::size_t>(k));
}

/// The size of one unit of residual k and its unit's name (the residual is in those units
/// times the solver's scaling: the message gives the miss in the unit).
std::pair<double, const char*> residual_unit(InsertionTarget::Kind kind, int k) {
  if (kind == InsertionTarget::Kind::state) {
    static constexpr std::array<std::pair<double, const char*>, 7> u{{{k_unit_altitude_m, "m"},
                                                                       {k_unit_speed_m_s, "m/s"},
                                                                       {k_unit_angle_rad, "rad"},
                                                                       {k_unit_plane_m, "m"},
                                                                       {k_unit_speed_m_s, "m/s"},
                                                                       {k_unit_angle_rad, "rad"},
                                                                       {k_unit_angle_rad, "-"}}};
    return u.at(static_cast<std::size_t>(k));
  }
  static constexpr std::array<std::pair<double, const char*>, 7> u{{{k_unit_speed_m_s, "m/s"},
                                                                     {k_unit_speed_m_s, "m/s"},
                                                                     {k_unit_plane_m, "m"},
                                                                     {k_unit_speed_m_s, "m/s"},
                                                                     {k_unit_angle_rad, "rad"},
                                                                     {k_unit_angle_rad, "rad"},
                                                                     {k_unit_angle_rad, "-"}}};
  return u.at(static_cast<std::size_t>(k));
}

/// Limits a Newton step so that t_go stays positive and the mass finite.
double step_limit(const Vec7& z, const Vec7& dz, double t_max_s) {
  double alpha = 1.0;
  const double t_new = (z[6] + dz[6]) * k_tau_s;
  if (t_new < 0.1 * z[6] * k_tau_s) alpha = 0.9 * z[6] / std::abs(dz[6]);
  if (t_new > t_max_s && dz[6] > 0) alpha = std::min(alpha, (t_max_s / k_tau_s - z[6]) / dz[6]);
  return std::clamp(alpha, 0.0, 1.0);
}

/// z + alpha dz with the largest alpha = 1, 1/2, ... (12 halvings, within step_limit) that
/// lowers |e|, or empty.
template <typename Problem>
bool line_search(const Problem& problem, const Vec7& dz, double t_max_s, Vec7& z, Vec7& e) {
  const double merit = e.norm();
  double alpha = step_limit(z, dz, t_max_s);
  for (int halving = 0; halving <= 12; ++halving, alpha *= 0.5) {
    const Vec7 z_try = z + alpha * dz;
    const Vec7 e_try = problem.residual(z_try);
    if (e_try.norm() < merit) {
      z = z_try;
      e = e_try;
      return true;
    }
  }
  return false;
}

/// One iteration: the Newton step with a line search; where it does not descend (far from
/// the solution, an ill-conditioned Jacobian), Levenberg-Marquardt steps
/// (J^T J + mu diag(J^T J)) dz = -J^T e with mu = 1e-4 ... 1e4, the first that descends.
template <typename Problem>
bool descend(const Problem& problem, Vec7& z, Vec7& e, double t_max_s) {
  const Mat7 j = problem.jacobian(z, e);
  if (line_search(problem, Vec7(j.fullPivLu().solve(-e)), t_max_s, z, e)) return true;
  const Mat7 jtj = j.transpose() * j;
  const Vec7 g = j.transpose() * e;
  for (double mu = 1e-4; mu <= 1e4; mu *= 10.0) {
    Mat7 a = jtj;
    a.diagonal() *= 1.0 + mu;
    if (line_search(problem, Vec7(a.ldlt().solve(-g)), t_max_s, z, e)) return true;
  }
  return false;
}

}  // namespace

ExplicitSolution ExplicitGuidance::solve(const PoweredState& now, const BurnModel& burn,
                                         const ExplicitSolution* previous) const {
  if (previous != nullptr && previous->program.valid) {
    return solve_from(now, burn,
                      unknowns_of(previous->program, now.t_s,
                                  previous->t_go_s - (now.t_s - previous->program.t_ref_s)));
  }
  ExplicitSolution out = solve_from(now, burn, first_guess(target_, reference_, *gravity_, now, burn));
  if (out.converged || target_.kind == InsertionTarget::Kind::state) return out;
  // A free insertion point from a cold start can stall; the insertion at the orbit's state
  // nearest the current radius (state_near) is a fixed point that Newton finds more easily,
  // and its solution starts the free one.
  InsertionTarget fixed = target_;
  fixed.kind = InsertionTarget::Kind::state;
  const double r_a = target_.kind == InsertionTarget::Kind::apsis
                         ? -target_.mu_m3_s2 / (2.0 * target_.energy_j_kg)
                         : now.r_m.norm();
  const NearState near = state_near(target_, r_a);
  fixed.speed_m_s = near.speed_m_s;
  fixed.flight_path_rad = near.flight_path_rad;
  fixed.altitude_m = reference_.altitude_m(now.r_m.normalized() * near.radius_m);
  const ExplicitGuidance stepping_stone(fixed, reference_, gravity_, options_);
  const ExplicitSolution first = stepping_stone.solve(now, burn);
  if (!first.converged) return out;
  ExplicitSolution second = solve(now, burn, &first);
  second.iterations += first.iterations + out.iterations;
  second.predictions += first.predictions + out.predictions;
  return second.converged ? second : out;
}

ExplicitSolution ExplicitGuidance::solve_from(const PoweredState& now, const BurnModel& burn,
                                              const Eigen::Matrix<double, 7, 1>& z0) const {
  ExplicitSolution out;
  Vec7 z = z0;
  if (!(z[6] > 0.0)) z[6] = 1.0 / k_tau_s;
  const double free_flow_kg_s =
      burn.later.empty() ? burn.mass_flow_kg_s : burn.later.back().mass_flow_kg_s;
  const double t_max_s = burn.fixed_s() + k_max_mass_fraction_burnt *
                                              burn.free_burn_mass_kg(now.mass_kg) / free_flow_kg_s;
  const auto steps_for = [&](double t_go_s) { return free_burn_steps(burn, t_go_s); };
  Problem problem{*this, now, burn, steps_for(z[6] * k_tau_s)};
  Vec7 e = problem.residual(z);
  for (int round = 0; round < 2; ++round) {
    while (e.cwiseAbs().maxCoeff() > options_.tolerance && out.iterations < options_.max_iterations) {
      ++out.iterations;
      if (!descend(problem, z, e, t_max_s)) break;  // stalled
    }
    // Re-solve once on the step count the solution's t_go calls for (the count is fixed
    // within a solve so that the residual is smooth in t_go).
    const int wanted = steps_for(z[6] * k_tau_s);
    if (wanted == problem.steps) break;
    problem.steps = wanted;
    e = problem.residual(z);
  }
  out.program = program_of(z, now.t_s);
  const double norm = out.program.lambda.norm();  // 1 within the tolerance: make it exact
  out.program.lambda /= norm;
  out.program.lambda_dot_per_s /= norm;
  out.t_go_s = z[6] * k_tau_s;
  out.residual = e.cwiseAbs().maxCoeff();
  out.predictions = problem.predictions;
  out.converged = out.residual <= options_.tolerance && std::isfinite(out.residual);
  if (!out.converged) {
    int worst = 0;
    e.cwiseAbs().maxCoeff(&worst);
    out.message = fmt::format("no solution after {} iterations: the {} misses by {:.3g} {} "
                              "(t_go {:.3f} s)",
                              out.iterations, residual_name(target_.kind, worst),
                              e[worst] * residual_unit(target_.kind, worst).first,
                              residual_unit(target_.kind, worst).second, out.t_go_s);
  } else if (out.t_go_s > burn.longest_s()) {
    out.converged = false;
    out.message = fmt::format("the target needs a burn of {:.3f} s, more than the {:.3f} s "
                              "the propellant left allows",
                              out.t_go_s, burn.longest_s());
  } else if (out.t_go_s < burn.fixed_s()) {
    out.converged = false;
    out.message = fmt::format("the target is reached {:.3f} s from now, before the last "
                              "stage's burn starts ({:.3f} s from now): the later stages are "
                              "not needed",
                              out.t_go_s, burn.fixed_s());
  }
  return out;
}

}  // namespace simspace::guidance
