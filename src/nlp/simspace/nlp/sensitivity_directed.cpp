#include "simspace/nlp/sensitivity_directed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "simspace/core/error.hpp"

namespace simspace::nlp {

double parabola_vertex(double s0, double f0, double s1, double f1, double s2, double f2,
                       double& curvature) {
  // Divided differences: f = f0 + d01 (s - s0) + c2 (s - s0)(s - s1), f'' = 2 c2.
  const double d01 = (f1 - f0) / (s1 - s0);
  const double d12 = (f2 - f1) / (s2 - s1);
  const double c2 = (d12 - d01) / (s2 - s0);
  curvature = 2.0 * c2;
  if (!(c2 > 0.0) || !std::isfinite(c2)) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * (s0 + s1) - 0.5 * d01 / c2;
}

SensitivityDirectedMinimiser::SensitivityDirectedMinimiser(UnconstrainedOptions options,
                                                           SensitivityDirectedOptions search)
    : UnconstrainedMinimiser(options), search_(search) {
  if (search_.trials_per_variable < 1 || search_.trials_per_variable > 20) {
    throw InputError("nlp.sensitivity_directed.trials_per_variable", "expected 1 to 20");
  }
  if (!(search_.initial_step > 0.0) || !std::isfinite(search_.initial_step)) {
    throw InputError("nlp.sensitivity_directed.initial_step", "expected a step > 0");
  }
}

namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();
/// A move grows at most this factor beyond the farthest point flown along its line: an
/// expansion (no parabola to go by) by k_max_expansion, the vertex of a convex parabola by
/// k_max_vertex_jump (a flight's J is not a parabola that far out).
constexpr double k_max_expansion = 4.0;
constexpr double k_max_vertex_jump = 100.0;
/// The pattern move's simulations: its first trial and the vertex of its parabola.
constexpr int k_pattern_trials = 2;

/// A point flown along a line: x + s d, and f there.
struct Sample {
  double s, f;
};

/// What a line search found: the best step and f there, and the curvature along the line
/// its last convex parabola measured (NaN: none).
struct LineResult {
  double s = 0.0, f = 0.0, curvature = k_nan;
};

std::pair<double, double> step_range(const VecX& x, const VecX& d, const VecX& lower,
                                     const VecX& upper);

/// The minimum-norm least-squares solution y of K(free, free) y = -rhs(free), in a vector of
/// K's size that is zero off `free`.
VecX solve_on(const Eigen::MatrixXd& k, const VecX& rhs, const std::vector<Eigen::Index>& free) {
  VecX out = VecX::Zero(k.rows());
  if (free.empty()) return out;
  const Eigen::MatrixXd k_ff = k(free, free);
  const VecX rhs_f = rhs(free);
  const VecX y = k_ff.completeOrthogonalDecomposition().solve(-rhs_f);
  out(free) = y;
  return out;
}

/// One minimisation's state (SensitivityDirectedMinimiser::do_minimise_with).
class Search {
 public:
  Search(const ScalarFunction& f, const VecX& lower, const VecX& upper,
         const UnconstrainedOptions& opt, const SensitivityDirectedOptions& so,
         const MinimiseControl& control, const VecX& x0)
      : f_(f), lower_(lower), upper_(upper), opt_(opt), so_(so), control_(control), x_(x0),
        n_(x0.size()), curvature_(VecX::Constant(n_, k_nan)),
        step_(VecX::Constant(n_, so.initial_step)),
        known_(Eigen::MatrixXd::Zero(n_, n_)) {
    per_gradient_ = evaluations_per_gradient(opt, control, n_);
  }

  UnconstrainedResult run();

 private:
  bool budget_left(int needed = 1) const { return evals_ + needed <= opt_.max_evaluations; }
  double eval(const VecX& x) {
    ++evals_;
    return f_(x);
  }
  void sensitivities();
  /// Variable i sits on a bound and its sensitivity points outwards: it does not move.
  bool held(Eigen::Index i) const {
    return (x_[i] <= lower_[i] && grad_[i] > 0.0) || (x_[i] >= upper_[i] && grad_[i] < 0.0);
  }
  double projected_gradient() const;
  std::vector<Eigen::Index> order() const;
  /// One cycle (steps 2 and 3); returns the largest relative move of a variable.
  double cycle();
  VecX direction(Eigen::Index i) const;
  void restoration_move();
  void move_along(const VecX& d, double& curvature_memory, double& step_memory);
  void move_variable(Eigen::Index i);
  void learned_moves(const VecX& cycle_start);
  void pattern_move(const VecX& cycle_start, double f_cycle_start);
  LineResult line_search(const VecX& d, std::vector<Sample> pts, double slope, double curvature,
                         double first_step, double s_min, double s_max, int trials);
  /// The next step and the value the parabola it came from predicts there (NaN: an
  /// expansion or a bisection, no prediction).
  Sample propose(const std::vector<Sample>& pts, double slope, double& curvature) const;

  const ScalarFunction& f_;
  const VecX& lower_;
  const VecX& upper_;
  const UnconstrainedOptions& opt_;
  const SensitivityDirectedOptions& so_;
  const MinimiseControl& control_;
  VecX x_;
  Eigen::Index n_;
  double fx_ = 0.0;
  int evals_ = 0;
  int per_gradient_ = 0;
  VecX grad_;
  /// A direction an earlier cycle's displacement found, with its move's memories.
  struct Learned {
    VecX d;
    double curvature, step;
  };
  std::vector<Learned> learned_;
  VecX curvature_;  ///< per variable: the last convex parabola's f'' (NaN: none yet)
  VecX step_;       ///< per variable: the size of its last move (its next first trial)
  Eigen::MatrixXd known_;
};

void Search::sensitivities() {
  minimiser_gradient(f_, x_, fx_, lower_, upper_, opt_, control_, grad_, known_);
  evals_ += per_gradient_;
}

/// max |g_i| over the variables free to move (not on a bound with g pointing outwards).
double Search::projected_gradient() const {
  double m = 0.0;
  for (Eigen::Index i = 0; i < n_; ++i) {
    if (!held(i)) m = std::max(m, std::abs(grad_[i]));
  }
  return m;
}

std::vector<Eigen::Index> Search::order() const {
  std::vector<Eigen::Index> idx(static_cast<std::size_t>(n_));
  std::iota(idx.begin(), idx.end(), Eigen::Index{0});
  std::stable_sort(idx.begin(), idx.end(), [&](Eigen::Index a, Eigen::Index b) {
    return so_.ascending ? std::abs(grad_[a]) < std::abs(grad_[b])
                         : std::abs(grad_[a]) > std::abs(grad_[b]);
  });
  return idx;
}

/// The next step to fly along a line: with two points, the vertex of the parabola through
/// them with the known slope at s = 0 (or a doubling / the other side without a slope); with
/// more, the vertex through the best point and its neighbours, or an expansion beyond the
/// best when it is the last point in its direction.
Sample Search::propose(const std::vector<Sample>& pts, double slope, double& curvature) const {
  std::vector<Sample> p = pts;
  std::sort(p.begin(), p.end(), [](const Sample& a, const Sample& b) { return a.s < b.s; });
  const auto best = static_cast<std::size_t>(
      std::min_element(p.begin(), p.end(), [](const Sample& a, const Sample& b) { return a.f < b.f; }) -
      p.begin());
  if (p.size() == 2) {
    const Sample& o = p[0].s == 0.0 ? p[1] : p[0];
    const double f0 = p[0].s == 0.0 ? p[0].f : p[1].f;
    if (std::isfinite(slope)) {
      const double c = 2.0 * (o.f - f0 - slope * o.s) / (o.s * o.s);
      if (c > 0.0) {
        curvature = c;
        return {-slope / c, f0 - slope * slope / (2.0 * c)};
      }
    }
    return {o.f < f0 ? 2.0 * o.s : -o.s, k_nan};
  }
  if (best == 0 || best == p.size() - 1) {
    const std::size_t in = best == 0 ? 1 : p.size() - 2;
    return {p[best].s + 2.0 * (p[best].s - p[in].s), k_nan};
  }
  const Sample& a = p[best - 1];
  const Sample& b = p[best];
  const Sample& c = p[best + 1];
  const double vertex = parabola_vertex(a.s, a.f, b.s, b.f, c.s, c.f, curvature);
  if (std::isfinite(vertex)) {
    const double d_ab = (b.f - a.f) / (b.s - a.s);
    return {vertex, a.f + d_ab * (vertex - a.s) + 0.5 * curvature * (vertex - a.s) * (vertex - b.s)};
  }
  // Collinear within round-off: bisect the wider side of the best point.
  const double left = b.s - a.s;
  const double right = c.s - b.s;
  return {left > right ? b.s - 0.5 * left : b.s + 0.5 * right, k_nan};
}

/// The trend analysis along x + s d from the points already flown (`pts`, s = 0 included):
/// at most `trials` simulations, each at the step `propose` gives (the first at the Newton
/// step of a known slope and curvature, else at `first_step`), within [s_min, s_max] and
/// k_max_expansion times the farthest point flown. It ends early when a flown vertex lands
/// where its parabola predicted (within a tenth of the decrease it brings): the trend is
/// resolved, and another simulation would refine what the next cycle refines anyway.
LineResult Search::line_search(const VecX& d, std::vector<Sample> pts, double slope,
                               double curvature, double first_step, double s_min, double s_max,
                               int trials) {
  const double f0 = fx_;
  const double resolution = opt_.x_tol * (1.0 + x_.lpNorm<Eigen::Infinity>()) /
                            std::max(d.lpNorm<Eigen::Infinity>(), 1e-300);
  LineResult out{0.0, f0, k_nan};
  const bool newton = std::isfinite(slope) && curvature > 0.0;
  Sample next{newton ? -slope / curvature : first_step,
              newton ? f0 - slope * slope / (2.0 * curvature) : k_nan};
  for (int k = 0; k < trials && budget_left(); ++k) {
    if (k > 0) next = propose(pts, slope, out.curvature);
    double reach = std::abs(first_step);
    for (const Sample& q : pts) reach = std::max(reach, std::abs(q.s));
    reach *= std::isfinite(next.f) ? k_max_vertex_jump : k_max_expansion;
    const double s = std::clamp(next.s, std::max(s_min, -reach), std::min(s_max, reach));
    const bool flown = std::any_of(pts.begin(), pts.end(), [&](const Sample& q) {
      return std::abs(q.s - s) <= resolution;
    });
    if (flown || !std::isfinite(s)) break;
    const double fs = eval(project_to_bounds(x_ + s * d, lower_, upper_));
    pts.push_back({s, fs});
    const bool best = fs < out.f;
    if (best) out = {s, fs, out.curvature};
    const bool predicted = s == next.s && std::isfinite(next.f) &&
                           std::abs(fs - next.f) <= 0.1 * std::abs(f0 - fs);
    if (best && predicted) break;
  }
  return out;
}

/// The direction of variable i's move: e_i, plus, where the caller knows a part K of the
/// Hessian (the method of multipliers' penalty, 2 K_k grad h_k grad h_k^T), the smallest
/// change c of the other free variables that keeps d^T K d least: K_ff c = -K_fi (least
/// squares, minimum norm). Under a penalty that is the move of variable i along the
/// constraints, the others following only as far as the constraints need; without one it is
/// the paper's move of variable i alone.
VecX Search::direction(Eigen::Index i) const {
  std::vector<Eigen::Index> free;
  for (Eigen::Index j = 0; j < n_; ++j) {
    if (j != i && x_[j] > lower_[j] && x_[j] < upper_[j] && known_(i, j) != 0.0) free.push_back(j);
  }
  VecX d = solve_on(known_, known_.col(i), free);
  d[i] = 1.0;
  return d;
}

/// The steps s that keep x + s d in the box.
std::pair<double, double> step_range(const VecX& x, const VecX& d, const VecX& lower,
                                     const VecX& upper) {
  double lo = -k_inf, hi = k_inf;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    if (d[j] == 0.0) continue;
    const double a = (lower[j] - x[j]) / d[j], b = (upper[j] - x[j]) / d[j];
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  return {std::min(lo, 0.0), std::max(hi, 0.0)};
}

void Search::move_along(const VecX& d, double& curvature_memory, double& step_memory) {
  const double slope = grad_.dot(d);
  double curvature = curvature_memory;
  const double known = d.dot(known_ * d);
  if (!(curvature > 0.0) && known > 0.0) curvature = known;
  const double first = slope > 0.0 ? -step_memory : step_memory;
  const auto [s_min, s_max] = step_range(x_, d, lower_, upper_);
  const LineResult r =
      line_search(d, {{0.0, fx_}}, slope, curvature, first, s_min, s_max, so_.trials_per_variable);
  if (r.curvature > 0.0) curvature_memory = r.curvature;
  if (r.f < fx_) {
    x_ = project_to_bounds(x_ + r.s * d, lower_, upper_);
    fx_ = r.f;
    step_memory = std::abs(r.s);
  } else {
    step_memory *= 0.25;  // no better point along it: try closer next cycle
  }
}

void Search::move_variable(Eigen::Index i) {
  if (held(i)) return;
  move_along(direction(i), curvature_[i], step_[i]);
}

/// The directions earlier cycles' displacements found (Powell 1964), searched after the
/// variables' own moves; the cycle's displacement joins them, the oldest leaving beyond n.
void Search::learned_moves(const VecX& cycle_start) {
  for (Learned& l : learned_) {
    if (!budget_left()) return;
    move_along(l.d, l.curvature, l.step);
  }
  const VecX p = x_ - cycle_start;
  const double size = p.lpNorm<Eigen::Infinity>();
  if (size == 0.0) return;
  if (static_cast<Eigen::Index>(learned_.size()) >= n_) learned_.erase(learned_.begin());
  learned_.push_back({p / size, k_nan, size});
}

void Search::pattern_move(const VecX& cycle_start, double f_cycle_start) {
  const VecX d = x_ - cycle_start;
  if (d.lpNorm<Eigen::Infinity>() == 0.0) return;
  // s = -1 is the cycle's start, s = 0 its end; the first trial repeats the displacement.
  const LineResult r = line_search(d, {{-1.0, f_cycle_start}, {0.0, fx_}}, k_nan, k_nan, 1.0,
                                   -1.0, k_max_expansion, k_pattern_trials);
  if (r.f < fx_) {
    x_ = project_to_bounds(x_ + r.s * d, lower_, upper_);
    fx_ = r.f;
  }
}

/// Where the caller knows a part K of the Hessian (a penalty's), the move across the
/// constraints that the moves along them cannot make: the minimum-norm Gauss-Newton step
/// d = -K^+ g on the free variables, searched like a variable's move (first trial s = 1).
void Search::restoration_move() {
  std::vector<Eigen::Index> free;
  for (Eigen::Index j = 0; j < n_; ++j) {
    if (!held(j)) free.push_back(j);
  }
  const VecX d = solve_on(known_, grad_, free);  // zero without a known K
  if (d.lpNorm<Eigen::Infinity>() == 0.0) return;
  const auto [s_min, s_max] = step_range(x_, d, lower_, upper_);
  const LineResult r = line_search(d, {{0.0, fx_}}, grad_.dot(d), d.dot(known_ * d), 1.0, s_min,
                                   s_max, so_.trials_per_variable);
  if (r.f < fx_) {
    x_ = project_to_bounds(x_ + r.s * d, lower_, upper_);
    fx_ = r.f;
  }
}

double Search::cycle() {
  const VecX start = x_;
  const double f_start = fx_;
  restoration_move();
  for (Eigen::Index i : order()) {
    if (!budget_left()) break;
    move_variable(i);
  }
  if (so_.pattern_move && budget_left()) pattern_move(start, f_start);
  learned_moves(start);
  return ((x_ - start).array().abs() / (1.0 + x_.array().abs())).maxCoeff();
}

UnconstrainedResult Search::run() {
  UnconstrainedResult r;
  fx_ = eval(x_);
  const double gradient_tol = control_.gradient_tol.value_or(opt_.gradient_tol);
  r.message = "evaluation budget exhausted";
  sensitivities();
  while (true) {
    if (projected_gradient() <= gradient_tol * std::max(1.0, std::abs(fx_))) {
      r.converged = true;
      r.message = "sensitivities below tolerance";
      break;
    }
    if (!budget_left(per_gradient_ + 1)) break;
    const double f_before = fx_;
    const double moved = cycle();
    ++r.iterations;
    if (!budget_left(per_gradient_)) break;
    sensitivities();
    if (f_before - fx_ <= opt_.f_tol * (1.0 + std::abs(fx_))) {
      r.converged = true;
      r.message = "J saturated: a whole cycle lowered it by no more than f_tol";
      break;
    }
    if (moved <= opt_.x_tol) {
      r.converged = true;
      r.message = "no variable moved by more than x_tol in a cycle";
      break;
    }
  }
  r.x = x_;
  r.f = fx_;
  r.evaluations = evals_;
  r.projected_gradient = projected_gradient();
  return r;
}

}  // namespace

UnconstrainedResult SensitivityDirectedMinimiser::do_minimise(const ScalarFunction& f,
                                                              const VecX& x0, const VecX& lower,
                                                              const VecX& upper) const {
  return do_minimise_with(f, x0, lower, upper, MinimiseControl{});
}

UnconstrainedResult SensitivityDirectedMinimiser::do_minimise_with(
    const ScalarFunction& f, const VecX& x0, const VecX& lower, const VecX& upper,
    const MinimiseControl& control) const {
  Search search(f, lower, upper, options(), search_, control, x0);
  return search.run();
}

}  // namespace simspace::nlp
