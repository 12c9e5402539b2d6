#include "simspace/trajopt/mission_nlp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <list>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <thread>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/core/text.hpp"
#include "simspace/nlp/finite_difference.hpp"
#include "simspace/nlp/nlopt_adapter.hpp"
#include "simspace/nlp/step_study.hpp"
#include "simspace/nlp/unconstrained.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/trajopt/mission_derivatives.hpp"

namespace simspace::trajopt {
namespace {

InputError problem_error(const std::string& field, const std::string& message) {
  return InputError("problem." + field, message);
}

/// The trajectory row read for an instant: the event sample of a phase end, else the first
/// or last row.
const std::vector<double>& row_at(const sim::RunResult& run, const RunInstant& at) {
  const auto& rows = run.trajectory.rows;
  if (rows.empty()) {
    throw NumericalError("the run produced no trajectory rows");
  }
  switch (at.kind) {
    case RunInstant::Kind::start:
      return rows.front();
    case RunInstant::Kind::end:
      return rows.back();
    case RunInstant::Kind::phase_end:
      for (const sim::EventRecord& e : run.events) {
        if (e.phase == at.phase && e.ends_phase && !e.sample.empty()) {
          return e.sample;
        }
      }
      return rows.back();
  }
  return rows.back();
}

/// xi samples of a path constraint (scaled, >= 0 when satisfied), their times, and the
/// largest excess over the limit [SI].
struct PathSamples {
  std::vector<double> t_s;
  std::vector<double> xi;
  double excess = -std::numeric_limits<double>::infinity();
};

PathSamples sample_path(const sim::RunResult& run, const PathConstraint& c) {
  PathSamples s;
  const std::size_t col = sim::column_index(c.column);
  const std::size_t t_col = sim::column_index("t");
  const auto& rows = run.trajectory.rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!c.phases.empty()) {
      const std::string& phase = run.trajectory.phase_names.at(run.trajectory.phase_of_row.at(i));
      if (std::find(c.phases.begin(), c.phases.end(), phase) == c.phases.end()) {
        continue;
      }
    }
    const double t = rows[i][t_col];
    if (!s.t_s.empty() && t <= s.t_s.back()) {
      continue;  // an event row at the instant of a grid row
    }
    const double value = rows[i][col];
    const double excess = c.sense == ConstraintSense::at_most ? value - c.limit : c.limit - value;
    s.excess = std::max(s.excess, excess);
    s.t_s.push_back(t);
    s.xi.push_back(-excess / c.scale);
  }
  return s;
}

double design_value(const std::vector<double>& values, int index) {
  return values.at(static_cast<std::size_t>(index));
}

/// The scaled constraint of a terminal constraint: (value - target) / scale for equal and
/// at_least... expressed so that >= 0 is satisfied for inequalities.
double scaled_terminal(const TerminalConstraint& c, double value) {
  switch (c.sense) {
    case ConstraintSense::equal:
    case ConstraintSense::at_least:
      return (value - c.target) / c.scale;
    case ConstraintSense::at_most:
      return (c.target - value) / c.scale;
  }
  return 0.0;
}

/// A run and everything read from it at one decision vector.
struct Point {
  MissionEvaluation eval;
  double objective_scaled = 0.0;
  VecX h;  ///< scaled equalities
  VecX g;  ///< scaled inequalities (terminal then path)
  sim::RunResult run;
};

/// Thrown by the evaluator of a solve whose run budget is spent. Not a std::exception, so
/// that no solver mistakes it for a failure of its own; solve_mission_nlp catches it.
struct RunBudgetExhausted {};

/// Evaluates the problem, with a cache of the most recent points so that I(x), h(x) and g(x)
/// at the same x cost one run, also when a solver asks for the objective's gradient and then
/// for the constraints' Jacobians at the same difference points (NLopt does). The points of
/// a gradient can be flown together on threads first (`prefetch`), each thread with its own
/// simulation; the cache then answers the solver's calls in its order, so the result and
/// the run numbering do not depend on the thread count.
class Evaluator {
 public:
  Evaluator(const MissionNlp& problem, int threads, bool resume = false,
            int max_runs = std::numeric_limits<int>::max())
      : problem_(problem),
        max_runs_(max_runs),
        capacity_(2 * problem.variables.size() + 3),
        own_{problem.simulate, problem.resume},
        resume_(resume && problem.resume && problem.first_phase.size() == problem.variables.size()) {
    for (const DesignVariable& v : problem.variables) {
      scale_.push_back(v.scale > 0.0 ? v.scale : default_scale(v));
    }
    for (std::size_t k = 0; k < problem.terminal.size(); ++k) {
      (problem.terminal[k].sense == ConstraintSense::equal ? equal_ : unequal_).push_back(k);
    }
    const unsigned hardware = std::max(1U, std::thread::hardware_concurrency());
    threads_ = problem.make_simulation ? (threads > 0 ? static_cast<unsigned>(threads) : hardware)
                                       : 1U;
  }
  std::vector<double> to_si(const VecX& x) const {
    std::vector<double> v(scale_.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = x[static_cast<Eigen::Index>(i)] * scale_[i];
    }
    return v;
  }
  VecX to_scaled(const std::vector<double>& v) const {
    VecX x(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
      x[static_cast<Eigen::Index>(i)] = v[i] / scale_[i];
    }
    return x;
  }
  const std::vector<double>& scales() const { return scale_; }
  Eigen::Index equalities() const { return static_cast<Eigen::Index>(equal_.size()); }
  Eigen::Index inequalities() const {
    return static_cast<Eigen::Index>(unequal_.size() + problem_.path.size());
  }

  /// The evaluation at x, from the cache when x is one of the last 2n + 3 points (enough for
  /// a central-difference gradient and its base point). The reference stays valid until
  /// capacity further new points have been evaluated.
  const Point& at(const VecX& x) {
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if (it->first.size() == x.size() && it->first == x) {
        cache_.splice(cache_.begin(), cache_, it);  // most recent first; references stay valid
        return cache_.front().second;
      }
    }
    if (simulations_ >= max_runs_) throw RunBudgetExhausted{};
    insert(x, compute(own_, to_si(x)));
    return cache_.front().second;
  }

  /// Flies the points not yet cached together, on up to `threads` threads, and caches them in
  /// the given order (at most `capacity` of them: a longer list is cut).
  void prefetch(std::span<const VecX> points) {
    std::vector<const VecX*> todo;
    for (const VecX& x : points) {
      const bool known = cached(x) || std::any_of(todo.begin(), todo.end(),
                                                  [&](const VecX* t) { return *t == x; });
      if (!known && todo.size() < capacity_) todo.push_back(&x);
    }
    // No more than the budget allows: the solver's own call past it stops the solve.
    const auto left = static_cast<std::size_t>(std::max(0, max_runs_ - simulations_));
    if (todo.size() > left) todo.resize(left);
    if (threads_ < 2 || todo.size() < 2) return;  // the calls themselves will fly them
    std::vector<std::optional<Point>> done(todo.size());
    std::vector<std::exception_ptr> failed(todo.size());
    fly_together(todo, done, failed);
    for (std::size_t k = 0; k < todo.size(); ++k) {
      if (failed[k]) continue;  // the solver's own call flies it again and sees the error
      insert(*todo[k], std::move(*done[k]));
    }
  }

  Point compute(const MissionRuns& runs, const std::vector<double>& values) const {
    Point p;
    const auto [base, phase] = resumable(values);
    p.run = base != nullptr ? runs.resume(values, *base, phase) : runs.simulate(values);
    if (base != nullptr) ++resumed_;
    p.eval.values_si = values;
    p.eval.stop = p.run.reason;
    const MissionObjective& o = problem_.objective;
    p.eval.objective = o.design_variable >= 0 ? design_value(values, o.design_variable)
                                              : read_run_value(p.run, o.value);
    p.objective_scaled = (o.maximise ? -p.eval.objective : p.eval.objective) / o.scale;

    p.h.resize(equalities());
    p.g.resize(inequalities());
    double worst = 0.0;
    std::vector<double> terminal_values(problem_.terminal.size());
    for (std::size_t k = 0; k < problem_.terminal.size(); ++k) {
      const TerminalConstraint& c = problem_.terminal[k];
      const double v = c.design_variable >= 0 ? design_value(values, c.design_variable)
                                              : read_run_value(p.run, c.value);
      terminal_values[k] = v;
      worst = std::max(worst, terminal_violation(c, v) / std::max(c.tolerance, 1e-300));
      p.eval.constraints.push_back(v);
    }
    for (std::size_t i = 0; i < equal_.size(); ++i) {
      const std::size_t k = equal_[i];
      p.h[static_cast<Eigen::Index>(i)] = scaled_terminal(problem_.terminal[k], terminal_values[k]);
    }
    for (std::size_t i = 0; i < unequal_.size(); ++i) {
      const std::size_t k = unequal_[i];
      p.g[static_cast<Eigen::Index>(i)] = scaled_terminal(problem_.terminal[k], terminal_values[k]);
    }
    for (std::size_t k = 0; k < problem_.path.size(); ++k) {
      const PathConstraint& c = problem_.path[k];
      const PathSamples s = sample_path(p.run, c);
      double t_s_value = 0.0;
      if (s.t_s.size() >= 2) {
        t_s_value = nlp::path_constraint_functional(s.t_s, s.xi, c.constants);
      } else if (s.t_s.size() == 1) {
        t_s_value = s.xi.front();
      }
      p.g[static_cast<Eigen::Index>(unequal_.size() + k)] = t_s_value;
      p.eval.constraints.push_back(t_s_value);
      if (!s.t_s.empty()) {
        worst = std::max(worst, std::max(0.0, s.excess) / std::max(c.tolerance, 1e-300));
      }
    }
    p.eval.max_violation = worst;
    return p;
  }

  int simulations() const { return simulations_; }
  int resumed() const { return resumed_; }

 private:
  /// The cached run that `values` can resume, and the phase to resume it at: the run whose
  /// values differ from `values` only in variables that act from some phase on, with the
  /// latest such phase (and a checkpoint there). {nullptr, 0} when there is none.
  std::pair<const sim::RunResult*, std::size_t> resumable(const std::vector<double>& values) const {
    std::pair<const sim::RunResult*, std::size_t> best{nullptr, 0};
    if (!resume_) return best;
    for (const auto& [x, point] : cache_) {
      const std::vector<double>& other = point.eval.values_si;
      int phase = std::numeric_limits<int>::max();
      for (std::size_t i = 0; i < values.size() && phase > 0; ++i) {
        if (values[i] != other[i]) phase = std::min(phase, problem_.first_phase[i]);
      }
      if (phase <= 0 || phase == std::numeric_limits<int>::max()) continue;
      const auto p = static_cast<std::size_t>(phase);
      const auto& c = point.run.checkpoints;
      const bool kept = std::any_of(c.begin(), c.end(), [&](const auto& k) { return k.phase == p; });
      if (kept && p > best.second) best = {&point.run, p};
    }
    return best;
  }

  bool cached(const VecX& x) const {
    return std::any_of(cache_.begin(), cache_.end(), [&](const auto& e) {
      return e.first.size() == x.size() && e.first == x;
    });
  }

  /// Numbers the run and puts it first in the cache.
  void insert(const VecX& x, Point p) {
    p.eval.simulation = ++simulations_;
    if (cache_.size() >= capacity_) {
      cache_.pop_back();
    }
    cache_.emplace_front(x, std::move(p));
  }

  /// Flies todo[k] into done[k] (or its exception into failed[k]) on the threads, thread w
  /// with simulation w (0: the problem's own, the others made once and kept).
  void fly_together(const std::vector<const VecX*>& todo, std::vector<std::optional<Point>>& done,
                    std::vector<std::exception_ptr>& failed) {
    const std::size_t workers = std::min<std::size_t>(threads_, todo.size());
    while (extra_.size() + 1 < workers) extra_.push_back(problem_.make_simulation());
    std::atomic<std::size_t> next{0};
    const auto work = [&](std::size_t w) {
      const MissionRuns& runs = w == 0 ? own_ : extra_[w - 1];
      for (std::size_t k = next++; k < todo.size(); k = next++) {
        try {
          done[k] = compute(runs, to_si(*todo[k]));
        } catch (...) {
          failed[k] = std::current_exception();
        }
      }
    };
    std::vector<std::jthread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
  }

  const MissionNlp& problem_;
  int max_runs_;
  std::vector<double> scale_;
  std::vector<std::size_t> equal_;
  std::vector<std::size_t> unequal_;
  std::size_t capacity_;
  std::list<std::pair<VecX, Point>> cache_;  ///< most recently used first
  int simulations_ = 0;
  unsigned threads_ = 1;
  MissionRuns own_;                 ///< the calling thread's simulation
  std::vector<MissionRuns> extra_;  ///< the simulations of threads 1, 2, ...
  bool resume_ = false;
  mutable std::atomic<int> resumed_{0};  ///< runs flown from a checkpoint (compute is const)
};

/// The best point flown so far (what a solve that did not converge returns, whatever point
/// its solver stopped at: SLSQP stops at its last trial point, which can be less feasible
/// than the iterate before): among the points within every constraint tolerance
/// (max_violation <= 1), the best objective; while none is, the smallest max_violation. Ties
/// keep the earlier point.
class BestPoint {
 public:
  explicit BestPoint(bool maximise) : maximise_(maximise) {}

  /// Considers the point `p` at scaled x (a point already offered costs one comparison).
  void offer(const VecX& x, const Point& p) {
    if (have_ && p.eval.simulation == point_.eval.simulation) return;
    if (!have_ || better(p.eval, point_.eval)) {
      x_ = x;
      point_ = p;
      have_ = true;
    }
  }
  const VecX& x() const { return x_; }
  const Point& point() const { return point_; }

 private:
  bool better(const MissionEvaluation& a, const MissionEvaluation& b) const {
    const bool a_within = a.max_violation <= 1.0;
    const bool b_within = b.max_violation <= 1.0;
    if (a_within != b_within) return a_within;
    if (!a_within) return a.max_violation < b.max_violation;
    return maximise_ ? a.objective > b.objective : a.objective < b.objective;
  }

  bool maximise_;
  bool have_ = false;
  VecX x_;
  Point point_;
};

}  // namespace

double default_scale(const DesignVariable& v) {
  if (std::isfinite(v.lower) && std::isfinite(v.upper) && v.upper > v.lower) {
    return v.upper - v.lower;
  }
  return std::max(std::abs(v.initial), 1.0);
}

void validate(const MissionNlp& p) {
  if (p.variables.empty()) {
    throw problem_error("design_variables", "expected at least one design variable");
  }
  if (!p.simulate) {
    throw problem_error("simulate", "no simulation given");
  }
  std::set<std::string> names;
  for (const DesignVariable& v : p.variables) {
    const std::string key = "design_variables." + v.name;
    if (!names.insert(v.name).second) {
      throw problem_error(key, "duplicate design variable name");
    }
    if (!(v.lower <= v.upper)) {
      throw problem_error(key, fmt::format("lower bound {} exceeds upper bound {}", v.lower, v.upper));
    }
    if (!(v.initial >= v.lower && v.initial <= v.upper)) {
      throw problem_error(key, fmt::format("initial value {} outside the bounds [{}, {}]",
                                           v.initial, v.lower, v.upper));
    }
    if (!(v.scale >= 0.0) || !std::isfinite(v.scale)) {
      throw problem_error(key + ".scale", "expected a finite scale > 0");
    }
  }
  const auto check_index = [&](int index, const std::string& key) {
    if (index >= static_cast<int>(p.variables.size())) {
      throw problem_error(key, "design variable index out of range");
    }
  };
  const auto check_value = [&](const RunValue& v, int dv, const std::string& key) {
    check_index(dv, key);
    if (dv < 0 && !v.derived) {
      (void)sim::column_index(v.column);
      if (v.at.kind == RunInstant::Kind::phase_end && v.at.phase.empty()) {
        throw problem_error(key + ".at", "expected a phase name");
      }
    }
  };
  check_value(p.objective.value, p.objective.design_variable, "objective");
  if (!(p.objective.scale > 0.0)) {
    throw problem_error("objective.scale", "expected a scale > 0");
  }
  for (const TerminalConstraint& c : p.terminal) {
    const std::string key = "constraints." + c.label;
    check_value(c.value, c.design_variable, key);
    if (!(c.scale > 0.0) || !(c.tolerance > 0.0)) {
      throw problem_error(key, "expected scale > 0 and tolerance > 0");
    }
  }
  for (const PathConstraint& c : p.path) {
    const std::string key = "constraints." + c.label;
    (void)sim::column_index(c.column);
    if (c.sense == ConstraintSense::equal) {
      throw problem_error(key, "a path constraint is a limit (max or min), not an equality");
    }
    if (!(c.scale > 0.0) || !(c.tolerance > 0.0)) {
      throw problem_error(key, "expected scale > 0 and tolerance > 0");
    }
  }
}

double terminal_violation(const TerminalConstraint& c, double value) {
  switch (c.sense) {
    case ConstraintSense::equal:
      return std::abs(value - c.target);
    case ConstraintSense::at_least:
      return std::max(0.0, c.target - value);
    case ConstraintSense::at_most:
      return std::max(0.0, value - c.target);
  }
  return 0.0;
}

double path_extreme(const sim::RunResult& run, const PathConstraint& c) {
  const double excess = sample_path(run, c).excess;  // -inf when no row applies
  return c.sense == ConstraintSense::at_most ? c.limit + excess : c.limit - excess;
}

double read_run_value(const sim::RunResult& run, const RunValue& value) {
  if (value.derived) {
    const auto it = run.derived_values.find(value.column);
    if (it == run.derived_values.end()) {
      throw NumericalError("the simulation computed no value '" + value.column + "'");
    }
    return it->second;
  }
  return row_at(run, value.at)[sim::column_index(value.column)];
}

void check_method_name(const std::string& method) {
  const std::string prefix = "nlopt:";
  if (method == "multipliers") return;
  if (method.rfind(prefix, 0) == 0) {
    nlp::check_nlopt_algorithm(method.substr(prefix.size()), "solver.method");
    return;
  }
  throw InputError("solver.method", "unknown method " + quoted_value(method) +
                                        ": expected multipliers or nlopt:<ALGORITHM>");
}

void check_minimiser_name(const std::string& minimiser) {
  (void)nlp::make_minimiser(minimiser, {}, "solver.minimiser");
}

MissionEvaluation evaluate_mission(const MissionNlp& problem,
                                   const std::vector<double>& values_si) {
  validate(problem);
  Evaluator e(problem, 1);
  MissionEvaluation eval = e.compute(MissionRuns{problem.simulate, problem.resume}, values_si).eval;
  eval.simulation = 1;
  return eval;
}

namespace {

/// The NLP result of a solve stopped by its run budget, at the best point flown (scaled x).
nlp::NlpResult budget_exhausted(const VecX& x, int max_runs, int outer_iterations) {
  nlp::NlpResult r;
  r.x = x;
  r.outer = outer_iterations;
  r.converged = false;
  r.message = fmt::format(
      "run budget exhausted: the {} runs of solver.max_runs were spent before convergence",
      max_runs);
  return r;
}

/// One violation tolerance for the scaled NLP: the tightest tolerance / scale (the solver's
/// own default when there are no constraints).
double violation_tolerance(const MissionNlp& problem, const MissionNlpOptions& options) {
  double tol = std::numeric_limits<double>::infinity();
  for (const TerminalConstraint& c : problem.terminal) {
    tol = std::min(tol, c.tolerance / c.scale);
  }
  for (const PathConstraint& c : problem.path) {
    tol = std::min(tol, c.tolerance / c.scale);
  }
  return std::isfinite(tol) ? tol : options.multipliers.violation_tol;
}

/// Records one iterate: its number, x (scaled) and the outer iteration's record (null for
/// the start and for a direct NLopt method).
using IterateRecorder = std::function<void(int, const VecX&, const nlp::OuterIterate*)>;

/// Runs the method of `options` on the scaled NLP from x0, recording its iterates.
nlp::NlpResult run_solver(const nlp::NlpProblem& nlp, const VecX& x0,
                          const MissionNlpOptions& options, double violation_tol,
                          const IterateRecorder& record) {
  if (options.method == "multipliers") {
    nlp::MultiplierOptions mo = options.multipliers;
    mo.violation_tol = violation_tol;
    int outer = 0;
    mo.on_outer = [&](const nlp::OuterIterate& o, const VecX& x) { record(++outer, x, &o); };
    nlp::UnconstrainedOptions io = options.inner;
    io.max_evaluations = std::min(io.max_evaluations, options.max_simulations);
    const std::unique_ptr<nlp::UnconstrainedMinimiser> inner =
        nlp::make_minimiser(options.minimiser, io, "solver.minimiser");
    return nlp::solve_method_of_multipliers(nlp, x0, *inner, mo);
  }
  if (options.method.rfind("nlopt:", 0) == 0) {
    // One history row per gradient evaluation (SLSQP: per major iterate).
    int iteration = 0;
    VecX last = x0;
    const std::function<void(const VecX&)> on_gradient = [&](const VecX& x) {
      if (x != last) {
        record(++iteration, x, nullptr);
        last = x;
      }
    };
    nlp::NlpResult result = nlp::solve_with_nlopt(
        nlp, x0, options.method.substr(6), options.inner.x_tol, violation_tol,
        options.max_simulations, options.inner.differences, on_gradient);
    if (result.x != last) {
      record(++iteration, result.x, nullptr);
    }
    return result;
  }
  check_method_name(options.method);  // throws: no other method is known
  throw InputError("solver.method", "unknown method '" + options.method + "'");
}

/// The evaluation of one scaled x, offering it to the best point (see solve_mission_nlp).
using PointAt = std::function<const Point&(const VecX&)>;

/// Eq. 57 on the scaled decision vector, every function reading `point`.
nlp::NlpProblem scaled_problem(const MissionNlp& problem, const Evaluator& ev,
                               const PointAt& point) {
  nlp::NlpProblem nlp;
  nlp.n = static_cast<int>(problem.variables.size());
  std::vector<double> lower;
  std::vector<double> upper;
  for (const DesignVariable& v : problem.variables) {
    lower.push_back(v.lower);
    upper.push_back(v.upper);
  }
  nlp.lower = ev.to_scaled(lower);
  nlp.upper = ev.to_scaled(upper);
  nlp.objective = [point](const VecX& x) { return point(x).objective_scaled; };
  if (ev.equalities() > 0) {
    nlp.equalities = [point](const VecX& x) { return point(x).h; };
  }
  if (ev.inequalities() > 0) {
    nlp.inequalities = [point](const VecX& x) { return point(x).g; };
  }
  return nlp;
}

/// F = (I, h, g) scaled, the functions the solvers difference, stacked.
VecX stacked_values(const PointAt& point, const VecX& x) {
  const Point& p = point(x);
  VecX f(1 + p.h.size() + p.g.size());
  f << p.objective_scaled, p.h, p.g;
  return f;
}

/// The difference scheme of the solve: the options' one, whose points fly together (on
/// threads), with each variable's step from a step study at x0 when asked for.
nlp::DifferenceScheme plan_differences(Evaluator& ev, const PointAt& point,
                                       const nlp::NlpProblem& nlp, const VecX& x0,
                                       const MissionNlpOptions& options, MissionNlpResult& r) {
  nlp::DifferenceScheme scheme = options.inner.differences;
  scheme.prefetch = [&ev](std::span<const VecX> points) { ev.prefetch(points); };
  if (options.study_difference_steps && scheme.steps.empty()) {
    nlp::StepStudyOptions so;
    so.prefetch = scheme.prefetch;
    const int before = ev.simulations();
    const nlp::StepStudyResult study = nlp::study_difference_steps(
        [&point](const VecX& x) { return stacked_values(point, x); }, x0,
        stacked_values(point, x0),
        nlp::lower_bounds(nlp), nlp::upper_bounds(nlp), so);
    r.step_study_simulations = ev.simulations() - before;
    scheme.steps = study.steps;
    // The study is of forward differences; a central difference balances truncation h^2
    // against noise 1 / h, at about h_forward^(2/3) when the derivatives are of order one.
    if (!scheme.forward) {
      for (double& h : scheme.steps) h = std::pow(h, 2.0 / 3.0);
    }
  }
  for (std::size_t i = 0; i < ev.scales().size(); ++i) {
    const double x_i = x0[static_cast<Eigen::Index>(i)];
    const double h = scheme.steps.empty() ? nlp::difference_step(x_i, scheme) : scheme.steps[i];
    r.difference_steps_si.push_back(h * ev.scales()[i]);
  }
  return scheme;
}

/// The scaled problem's derivatives at one x (those of scaled_problem's functions).
struct ScaledDerivatives {
  VecX x;
  VecX grad;
  MatX jac_h, jac_g;
};

/// The derivatives of scaled_problem from sensitivity runs, the last few points cached (a
/// solver asks for the gradient and then the Jacobians at the same x).
class SensitivityDerivatives {
 public:
  SensitivityDerivatives(const MissionNlp& problem, const Evaluator& ev, int& runs)
      : problem_(problem), ev_(ev), request_(sensitivity_request(problem)), runs_(runs) {
    if (!problem.fly_sensitivities) {
      throw InputError("solver.derivatives",
                       "sensitivities asked for, but the problem cannot fly them");
    }
  }

  const ScaledDerivatives& at(const VecX& x) {
    for (const ScaledDerivatives& d : cache_) {
      if (d.x == x) return d;
    }
    const std::vector<double> values = ev_.to_si(x);
    const sim::SensitivityRunResult run = problem_.fly_sensitivities(values, request_);
    ++runs_;
    const MissionDerivatives d = mission_derivatives(problem_, values, run, request_);
    if (cache_.size() == 4) cache_.erase(cache_.begin());
    cache_.push_back(scaled(x, d));
    return cache_.back();
  }

 private:
  /// d/dx of the scaled functions: x_i = value_i / scale_i, the objective +-value / scale,
  /// a terminal constraint (value - target) / scale (negated for at_most), T_s as it is.
  ScaledDerivatives scaled(const VecX& x, const MissionDerivatives& d) const {
    const Eigen::Index n = x.size();
    VecX unscale(n);
    for (Eigen::Index i = 0; i < n; ++i) unscale[i] = ev_.scales()[static_cast<std::size_t>(i)];
    ScaledDerivatives s;
    s.x = x;
    const MissionObjective& o = problem_.objective;
    s.grad = (o.maximise ? -1.0 : 1.0) / o.scale * d.d_objective.cwiseProduct(unscale);
    std::vector<RowVecX> h, g;
    for (std::size_t k = 0; k < problem_.terminal.size(); ++k) {
      const TerminalConstraint& c = problem_.terminal[k];
      const double sign = c.sense == ConstraintSense::at_most ? -1.0 : 1.0;
      const RowVecX row = sign / c.scale *
                          d.d_terminal.row(static_cast<Eigen::Index>(k)).cwiseProduct(
                              unscale.transpose());
      (c.sense == ConstraintSense::equal ? h : g).push_back(row);
    }
    for (Eigen::Index k = 0; k < d.d_path.rows(); ++k) {
      g.push_back(d.d_path.row(k).cwiseProduct(unscale.transpose()));
    }
    s.jac_h = MatX(static_cast<Eigen::Index>(h.size()), n);
    for (std::size_t k = 0; k < h.size(); ++k) s.jac_h.row(static_cast<Eigen::Index>(k)) = h[k];
    s.jac_g = MatX(static_cast<Eigen::Index>(g.size()), n);
    for (std::size_t k = 0; k < g.size(); ++k) s.jac_g.row(static_cast<Eigen::Index>(k)) = g[k];
    return s;
  }

  const MissionNlp& problem_;
  const Evaluator& ev_;
  sim::SensitivityRunOptions request_;
  int& runs_;
  std::vector<ScaledDerivatives> cache_;
};

/// The result's point, run, convergence and message. `end` is the evaluation at the
/// solver's end point when the solver converged (null otherwise): it is returned when it lies
/// within every tolerance, else the best point flown.
void set_outcome(MissionNlpResult& r, const Point* end, const BestPoint& best, int simulations) {
  const bool solved = end != nullptr && end->eval.max_violation <= 1.0;
  const Point& chosen = solved ? *end : best.point();
  r.values_si = chosen.eval.values_si;
  r.best = chosen.eval;
  r.run = chosen.run;
  r.simulations = simulations;
  r.converged = solved;
  r.message = r.nlp.message;
  if (!solved && best.x() != r.nlp.x) {
    r.message += fmt::format("; returned run {}, the best point flown, not the solver's last point",
                             chosen.eval.simulation);
  }
  if (chosen.eval.max_violation > 1.0) {
    r.message += fmt::format("; constraints NOT met: largest violation {:.3g} x its tolerance",
                             chosen.eval.max_violation);
  } else if (end != nullptr && !solved) {
    r.message += "; the solver's end point misses the tolerances";
  }
}

}  // namespace

MissionNlpResult solve_mission_nlp(const MissionNlp& problem, const MissionNlpOptions& options,
                                   const MissionProgress& progress) {
  validate(problem);
  if (options.max_simulations < 1) {
    throw InputError("solver.max_runs", "expected a run budget >= 1");
  }
  const auto t0 = std::chrono::steady_clock::now();
  Evaluator ev(problem, options.threads, options.resume_runs, options.max_simulations);
  BestPoint best(problem.objective.maximise);
  // Every evaluation the solvers ask for passes here, so that each point flown is offered.
  const auto point = [&](const VecX& x) -> const Point& {
    const Point& p = ev.at(x);
    best.offer(x, p);
    return p;
  };

  nlp::NlpProblem nlp = scaled_problem(problem, ev, point);
  MissionNlpResult r;
  std::optional<SensitivityDerivatives> derivatives;
  if (options.sensitivities) {
    derivatives.emplace(problem, ev, r.sensitivity_runs);
    // Each is asked for at a point the solver has evaluated: offered to the best point there.
    nlp.objective_gradient = [&](const VecX& x) { return derivatives->at(x).grad; };
    if (ev.equalities() > 0) {
      nlp.equality_jacobian = [&](const VecX& x) { return derivatives->at(x).jac_h; };
    }
    if (ev.inequalities() > 0) {
      nlp.inequality_jacobian = [&](const VecX& x) { return derivatives->at(x).jac_g; };
    }
  }
  const auto record = [&](int iteration, const VecX& x, const nlp::OuterIterate* outer) {
    MissionIterate it;
    it.iteration = iteration;
    if (outer != nullptr) {
      it.max_penalty = outer->max_penalty;
      it.inner_message = outer->inner_message;
    }
    // The iterate's evaluation; re-running at a point already cached costs nothing.
    it.point = point(x).eval;
    it.simulations = ev.simulations();
    r.iterations.push_back(it);
    if (progress) {
      progress(r.iterations.back());
    }
  };
  std::vector<double> initial;
  for (const DesignVariable& v : problem.variables) initial.push_back(v.initial);
  const VecX x0 = ev.to_scaled(initial);
  record(0, x0, nullptr);
  try {
    MissionNlpOptions planned = options;
    if (options.sensitivities) planned.study_difference_steps = false;  // nothing to difference
    planned.inner.differences = plan_differences(ev, point, nlp, x0, planned, r);
    r.nlp = run_solver(nlp, x0, planned, violation_tolerance(problem, options), record);
  } catch (const RunBudgetExhausted&) {
    r.nlp = budget_exhausted(best.x(), options.max_simulations,
                             static_cast<int>(r.iterations.size()) - 1);
  }

  // The solver's end point, when it converged (evaluated already: a cache hit, unless the
  // budget would be exceeded by flying it again).
  const Point* end = nullptr;
  if (r.nlp.converged) {
    try {
      end = &point(r.nlp.x);
    } catch (const RunBudgetExhausted&) {
      end = nullptr;  // the best point flown stands in
    }
  }
  set_outcome(r, end, best, ev.simulations());
  r.resumed_simulations = ev.resumed();
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace simspace::trajopt
