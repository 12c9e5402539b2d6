#include "simspace/trajopt/mission_derivatives.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "simspace/core/error.hpp"
#include "simspace/nlp/path_constraint.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::trajopt {
namespace {

/// The row of `column` in `columns`.
Eigen::Index row_of(const std::vector<std::size_t>& columns, const std::string& column) {
  const std::size_t c = sim::column_index(column);
  const auto it = std::find(columns.begin(), columns.end(), c);
  return static_cast<Eigen::Index>(it - columns.begin());
}

/// The columns of the run's samples.
const std::vector<std::size_t>& sampled(const sim::SensitivityRunOptions& request) {
  return request.sample_columns.empty() ? request.columns : request.sample_columns;
}

/// The value and gradient of a run value (or, when design_variable >= 0, of that variable).
std::pair<double, VecX> value_of(const RunValue& value, int design_variable,
                                 const std::vector<double>& values_si,
                                 const sim::SensitivityRunResult& run,
                                 const sim::SensitivityRunOptions& request) {
  const Eigen::Index n = static_cast<Eigen::Index>(values_si.size());
  if (design_variable >= 0) {
    return {values_si.at(static_cast<std::size_t>(design_variable)),
            VecX::Unit(n, design_variable)};
  }
  const sim::ColumnTangents* at = nullptr;
  switch (value.at.kind) {
    case RunInstant::Kind::start:
      if (!run.samples.empty()) at = &run.samples.front();
      break;
    case RunInstant::Kind::end:
      at = &run.final_columns;  // the last row, also of a run that stopped (read_run_value)
      break;
    case RunInstant::Kind::phase_end:
      at = &run.final_columns;  // a phase that never ended reads the last row
      for (std::size_t i = 0; i < run.phase_ends.size(); ++i) {
        if (run.phase_ends[i].name == value.at.phase) at = &run.phase_end_columns.at(i);
      }
      break;
  }
  if (at == nullptr || at->values.empty()) {
    throw NumericalError(fmt::format("the sensitivity run has no derivative of '{}' there ({})",
                                     value.column, run.message));
  }
  const Eigen::Index k = row_of(
      value.at.kind == RunInstant::Kind::start ? sampled(request) : request.columns, value.column);
  return {at->values.at(static_cast<std::size_t>(k)), at->d.row(k).transpose()};
}

/// T_s of eq. 59 over the run's samples of `c` and its gradient: dT/dxi_k by central
/// differences of the functional (a cheap function of the samples), times dxi_k/dp, and
/// dT/dt_k times dt_k/dp for the samples at events, whose instants move.
std::pair<double, VecX> path_of(const PathConstraint& c, const sim::SensitivityRunResult& run,
                                const sim::SensitivityRunOptions& request, Eigen::Index n) {
  std::map<std::size_t, std::string> names;
  for (const sim::PhaseEndTangent& e : run.phase_ends) names[e.phase] = e.name;
  const Eigen::Index k = row_of(sampled(request), c.column);
  const double sign = c.sense == ConstraintSense::at_most ? -1.0 : 1.0;  // xi = sign (v - limit)
  std::vector<double> t_s, xi;
  std::vector<VecX> d_xi, d_t;
  for (const sim::ColumnTangents& s : run.samples) {
    if (!c.phases.empty()) {
      const auto it = names.find(s.phase);
      if (it == names.end() ||
          std::find(c.phases.begin(), c.phases.end(), it->second) == c.phases.end()) {
        continue;
      }
    }
    if (!t_s.empty() && s.t_s <= t_s.back()) continue;  // an event row at a grid row's instant
    t_s.push_back(s.t_s);
    xi.push_back(sign * (s.values.at(static_cast<std::size_t>(k)) - c.limit) / c.scale);
    d_xi.push_back(sign * s.d.row(k).transpose() / c.scale);
    d_t.push_back(s.dt.size() == n ? VecX(s.dt.transpose()) : VecX::Zero(n));
  }
  if (xi.empty()) return {0.0, VecX::Zero(n)};
  if (xi.size() == 1) return {xi.front(), d_xi.front()};
  const double value = nlp::path_constraint_functional(t_s, xi, c.constants);
  // dT/d(entry i of `of`) by a central difference, the entry moved by h.
  auto partial = [&](std::vector<double>& of, std::size_t i, double h) {
    const double v = of[i];
    of[i] = v + h;
    const double hi = nlp::path_constraint_functional(t_s, xi, c.constants);
    of[i] = v - h;
    const double lo = nlp::path_constraint_functional(t_s, xi, c.constants);
    of[i] = v;
    return (hi - lo) / (2.0 * h);
  };
  VecX grad = VecX::Zero(n);
  for (std::size_t i = 0; i < xi.size(); ++i) {
    grad += partial(xi, i, 1e-7 * std::max(1.0, std::abs(xi[i]))) * d_xi[i];
    // An event's sample moves in time with p (the functional's trapezoid sees it); the move
    // stays within a quarter of the gaps to its neighbours (the times stay increasing).
    if (d_t[i].isZero(0.0)) continue;
    double h = 1e-7 * std::max(1.0, std::abs(t_s[i]));
    if (i > 0) h = std::min(h, 0.25 * (t_s[i] - t_s[i - 1]));
    if (i + 1 < t_s.size()) h = std::min(h, 0.25 * (t_s[i + 1] - t_s[i]));
    grad += partial(t_s, i, h) * d_t[i];
  }
  return {value, grad};
}

}  // namespace

sim::SensitivityRunOptions sensitivity_request(const MissionNlp& problem) {
  sim::SensitivityRunOptions o;
  auto add = [&](const RunValue& v, int design_variable, const std::string& key) {
    if (design_variable >= 0) return;
    if (v.derived) {
      throw InputError("solver.derivatives",
                       fmt::format("{} is a derived value of the run ('{}'): sensitivities do "
                                   "not differentiate it; use finite_differences",
                                   key, v.column));
    }
    const std::size_t c = sim::column_index(v.column);
    if (std::find(o.columns.begin(), o.columns.end(), c) == o.columns.end()) {
      o.columns.push_back(c);
    }
    if (v.at.kind == RunInstant::Kind::start) {
      o.grid_samples = true;
      if (std::find(o.sample_columns.begin(), o.sample_columns.end(), c) == o.sample_columns.end()) {
        o.sample_columns.push_back(c);
      }
    }
  };
  add(problem.objective.value, problem.objective.design_variable, "objective");
  for (const TerminalConstraint& c : problem.terminal) {
    add(c.value, c.design_variable, "constraint '" + c.label + "'");
  }
  for (const PathConstraint& c : problem.path) {
    RunValue v{c.column, {}, false};
    v.at.kind = RunInstant::Kind::start;  // sampled at every row, the start among them
    add(v, -1, "constraint '" + c.label + "'");
  }
  return o;
}

MissionDerivatives mission_derivatives(const MissionNlp& problem,
                                       const std::vector<double>& values_si,
                                       const sim::SensitivityRunResult& run,
                                       const sim::SensitivityRunOptions& request) {
  const Eigen::Index n = static_cast<Eigen::Index>(values_si.size());
  MissionDerivatives d;
  std::tie(d.objective, d.d_objective) = value_of(
      problem.objective.value, problem.objective.design_variable, values_si, run, request);
  d.d_terminal = MatX::Zero(static_cast<Eigen::Index>(problem.terminal.size()), n);
  for (std::size_t i = 0; i < problem.terminal.size(); ++i) {
    const auto [v, g] = value_of(problem.terminal[i].value, problem.terminal[i].design_variable,
                                 values_si, run, request);
    d.terminal.push_back(v);
    d.d_terminal.row(static_cast<Eigen::Index>(i)) = g.transpose();
  }
  d.d_path = MatX::Zero(static_cast<Eigen::Index>(problem.path.size()), n);
  for (std::size_t i = 0; i < problem.path.size(); ++i) {
    const auto [v, g] = path_of(problem.path[i], run, request, n);
    d.path.push_back(v);
    d.d_path.row(static_cast<Eigen::Index>(i)) = g.transpose();
  }
  return d;
}

}  // namespace simspace::trajopt
