#include "simspace/io/mission_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/range_safety_loader.hpp"
#include "simspace/io/range_safety_values.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/io/sensitivity_missions.hpp"
#include "simspace/nlp/path_constraint.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/flight_sensitivity.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/trajopt/mission_derivatives.hpp"

namespace simspace::io {
namespace fs = std::filesystem;
namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr double k_deg = std::numbers::pi / 180.0;
/// Default scale of a constraint, in multiples of its tolerance: a constraint is then of order
/// one in the NLP when it misses its target by a thousand tolerances.
constexpr double k_default_scale_per_tolerance = 1000.0;

/// A trajectory column's description, or a range-safety value's (range_safety_values.hpp).
const sim::ColumnInfo& column_info(std::string_view column) {
  if (is_range_safety_value(column)) return range_safety_value_info(column);
  return sim::trajectory_columns()[sim::column_index(column)];
}

/// The dimension of a trajectory column, from its SI unit: "1" is a plain number, and a space
/// between symbols ("Pa rad") is a product.
Dimension column_dimension(std::string_view column, const SourceLocation& where) {
  const std::string unit(column_info(column).unit);
  if (unit == "1") {
    return Dim::dimensionless;
  }
  std::string product = unit;
  for (char& c : product) {
    if (c == ' ') c = '*';
  }
  return parse_unit(product, where).dim;
}

/// Reads a quantity of a trajectory column, in SI (the column's stored unit).
double column_quantity(const ConfigNode& node, std::string_view column) {
  return node.quantity(column_dimension(column, node.where()));
}

/// The unit in which the outputs show a column (its written unit, e.g. deg).
std::string column_unit_text(std::string_view column) {
  return std::string(column_info(column).written_unit);
}

/// An SI value of a column in its written unit.
double written(std::string_view column, double value_si) {
  return column_info(column).written(value_si);
}

/// The objective's value as the outputs show it: a trajectory column in its written unit, a
/// design variable as given (SI).
double written_objective(const MissionProblem& p, double value) {
  const trajopt::MissionObjective& o = p.nlp.objective;
  return o.design_variable >= 0 ? value : written(o.value.column, value);
}

std::string unit_label(const Dimension& dim) {
  if (dim == Dim::angle) return "deg";
  if (dim == Dim::dimensionless) return "1";
  return si_unit(dim);
}

double to_display(double value_si, const Dimension& dim) {
  return dim == Dim::angle ? value_si / k_deg : value_si;
}

/// A quantity read without knowing its dimension in advance: its SI value and dimension
/// (nullopt dimension for a plain number).
struct LooseQuantity {
  double value_si = 0.0;
  std::optional<Dimension> dim;
  std::string unit;  ///< the unit as written, "" for a plain number
};

LooseQuantity loose_quantity(const ConfigNode& node) {
  const Quantity q = parse_quantity(node.as_string(), node.where());
  return LooseQuantity{q.value_si, q.has_unit ? std::optional<Dimension>(q.dim) : std::nullopt,
                       unit_text(node.as_string(), node.where())};
}

/// The bounds, initial value and scale of a design variable read by read_variable are
/// consistent (InputError at the variable otherwise).
void check_bounds(const ConfigNode& node, const trajopt::DesignVariable& v) {
  if (!(v.lower <= v.upper)) {
    throw InputError(node.at("upper").where(), "upper bound below the lower bound");
  }
  if (!(v.initial >= v.lower && v.initial <= v.upper)) {
    throw InputError(node.where(), fmt::format("initial value {} outside [{}, {}] (SI units)",
                                               v.initial, v.lower, v.upper));
  }
  if (node.find("scale") != nullptr && !(v.scale > 0.0)) {
    throw InputError(node.at("scale").where(), "expected a scale > 0");
  }
}

/// The dimension that a design variable's keys and quantities share, fixed by the first of
/// them written with a unit and checked against each one after.
class SharedDimension {
 public:
  /// Adopts the dimension of `q` (from `source`, e.g. "the mission's key k"), or throws
  /// InputError at `where` when it differs from the one adopted before.
  void agree(const LooseQuantity& q, const SourceLocation& where, const std::string& source) {
    if (!q.dim) return;
    if (dim_ && !(*dim_ == *q.dim)) {
      throw InputError(where, "expected " + describe(*dim_) + " like " + source_ + ", got " +
                                  describe(*q.dim));
    }
    if (!dim_) source_ = source;
    dim_ = q.dim;
  }
  Dimension value() const { return dim_.value_or(Dim::dimensionless); }

 private:
  std::optional<Dimension> dim_;
  std::string source_;
};

/// The location of the key `key` below `node` (present or not), for errors about it.
SourceLocation location_of(const ConfigNode& node, std::string_view key) {
  return SourceLocation{node.where().file, node.where().line,
                        node.where().key + "." + std::string(key)};
}

/// One entry of `keys:`: a key path, or {key: path, coefficient: c}.
DesignKey read_key_entry(const ConfigNode& entry) {
  DesignKey k;
  k.where = entry.where();
  if (entry.is_scalar()) {
    k.key = entry.as_string();
    return k;
  }
  if (!entry.is_map()) {
    fail_at(entry, "expected a mission key path or {key: path, coefficient: number}");
  }
  k.key = entry.at("key", "a key path of the mission").as_string();
  k.coefficient = entry.get_or("coefficient", 1.0);
  if (!(k.coefficient != 0.0)) {
    fail_at(entry.at("coefficient"), "expected a coefficient other than 0");
  }
  return k;
}

/// The keys of a design variable: `key: path` or `keys: [entry, ...]` (read_key_entry).
std::vector<DesignKey> read_keys(const ConfigNode& node) {
  const ConfigNode* one = node.find("key");
  const ConfigNode* many = node.find("keys");
  if (one != nullptr && many != nullptr) {
    fail_at(*many, "expected key: (one mission key) or keys: (a list of them), not both");
  }
  if (one != nullptr) {
    DesignKey k;
    k.key = one->as_string();
    k.where = one->where();
    return {k};
  }
  if (many == nullptr) {
    throw InputError(location_of(node, "key"),
                     "missing key 'key' (a key path of the mission, e.g. vehicle.payload.mass; "
                     "or keys: a list of them)");
  }
  std::vector<DesignKey> keys;
  for (const ConfigNode& entry : many->items()) keys.push_back(read_key_entry(entry));
  if (keys.empty()) fail_at(*many, "expected at least one mission key");
  return keys;
}

/// Throws InputError at the key's entry when it names an element of a list written as
/// `{values: [...], unit: u}`: its numbers are in u, and a key is written in SI.
void reject_common_unit_list(ConfigNode& tree, const DesignKey& k) {
  const std::size_t at = k.key.rfind(".values[");
  if (at == std::string::npos || k.key.back() != ']') return;
  const ConfigNode& list = node_at_path(tree, k.key.substr(0, at), k.where);
  if (list.is_map() && list.has("unit")) {
    throw InputError(k.where, "the key " + k.key + " is a number of a list with one unit for all; "
                              "write that list with a unit on each entry, e.g. [90 deg, 80 deg]");
  }
}

/// The mission's value at a design key (nullopt when the mission has none there).
std::optional<LooseQuantity> mission_value(ConfigNode& tree, const DesignKey& k) {
  reject_common_unit_list(tree, k);
  ConfigNode& target = node_at_path(tree, k.key, k.where);
  if (target.is_scalar()) return loose_quantity(target);
  if (!target.is_null()) {
    throw InputError(k.where, "the mission's value at " + k.key + " is not a single number");
  }
  return std::nullopt;
}

/// Resolves the keys of `k` in the mission: their common dimension (into `dim`), the base
/// values of an offset, and the initial value the mission gives the variable (nullopt when
/// it gives none: a key without a value, or values that differ; `why` says which).
std::optional<double> read_key_values(MissionKeyVariable& k, ConfigNode& tree,
                                      SharedDimension& dim, std::string& why) {
  std::optional<double> initial;
  bool agree = true;
  for (DesignKey& key : k.keys) {
    const std::optional<LooseQuantity> q = mission_value(tree, key);
    if (q) dim.agree(*q, key.where, "the mission's key " + key.key);
    if (q) key.unit = q->unit;
    if (k.mode == KeyMode::offset) {
      if (!q) throw InputError(key.where, "an offset needs the mission's value at " + key.key);
      key.base_si = q->value_si;
      continue;
    }
    if (!q) {
      why = " (the mission has no value at " + key.key + ")";
      agree = false;
      continue;
    }
    const double value = q->value_si / key.coefficient;
    if (initial && *initial != value) {
      why = " (the mission's values of the keys differ, e.g. at " + key.key + ")";
      agree = false;
    }
    if (!initial) initial = value;
  }
  if (k.mode == KeyMode::offset) return 0.0;  // the mission as written
  return agree ? initial : std::nullopt;
}

/// Reads one design variable; `tree` is the mission tree (the keys' current values give the
/// default initial value).
std::pair<trajopt::DesignVariable, MissionKeyVariable> read_variable(const ConfigNode& node,
                                                                 ConfigNode& tree) {
  trajopt::DesignVariable v;
  MissionKeyVariable k;
  v.name = node.at("name", "the variable's name").as_string();
  k.keys = read_keys(node);
  if (const ConfigNode* mode = node.find("mode")) {
    k.mode = mode->as_one_of({"value", "offset"}) == "offset" ? KeyMode::offset : KeyMode::value;
  }
  SharedDimension dim;
  std::string why;
  const std::optional<double> mission_initial = read_key_values(k, tree, dim, why);
  std::string problem_unit;  // the first unit of initial, lower, upper
  const auto read = [&](std::string_view key, std::optional<double> fallback) -> double {
    const ConfigNode* n = node.find(key);
    if (n == nullptr) {
      if (!fallback) {
        throw InputError(location_of(node, key), "missing key '" + std::string(key) + "'" +
                                                     (key == "initial" ? why : std::string()));
      }
      return *fallback;
    }
    const LooseQuantity q = loose_quantity(*n);
    dim.agree(q, n->where(), "the variable's keys");
    if (problem_unit.empty() && key != "scale") problem_unit = q.unit;
    return q.value_si;
  };
  v.initial = read("initial", mission_initial);
  v.lower = read("lower", -k_inf);
  v.upper = read("upper", k_inf);
  v.scale = read("scale", 0.0);
  k.dim = dim.value();
  for (DesignKey& key : k.keys) {
    if (key.unit.empty()) key.unit = problem_unit;
  }
  check_bounds(node, v);
  return {v, k};
}

trajopt::RunInstant read_instant(const ConfigNode& node) {
  trajopt::RunInstant at;
  const std::string text = node.as_string();
  if (text == "start") {
    at.kind = trajopt::RunInstant::Kind::start;
  } else if (text == "end") {
    at.kind = trajopt::RunInstant::Kind::end;
  } else {
    at.kind = trajopt::RunInstant::Kind::phase_end;
    at.phase = text;
  }
  return at;
}

int variable_index(const std::vector<trajopt::DesignVariable>& vars, std::string_view name) {
  for (std::size_t i = 0; i < vars.size(); ++i) {
    if (vars[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

/// The instant of a value of the whole run (a range-safety value): `at` absent or `end`.
trajopt::RunInstant read_whole_run_instant(const ConfigNode& node) {
  if (const ConfigNode* at = node.find("at"); at != nullptr && at->as_string() != "end") {
    throw InputError(at->where(), "a range-safety value belongs to the whole flight: drop "
                                  "'at' (or write at: end)");
  }
  if (const ConfigNode* ph = node.find("phases")) {
    throw InputError(ph->where(), "a range-safety value belongs to the whole flight: drop "
                                  "'phases'");
  }
  return {trajopt::RunInstant::Kind::end, ""};
}

void check_phase(const trajopt::RunInstant& at, const std::set<std::string>& phases,
                 const ConfigNode& where) {
  if (at.kind == trajopt::RunInstant::Kind::phase_end && phases.count(at.phase) == 0) {
    std::string list;
    for (const std::string& p : phases) list += (list.empty() ? "" : ", ") + p;
    throw InputError(where.where(), "expected start, end or a phase name (" + list + "), got '" +
                                        at.phase + "'");
  }
}

trajopt::MissionObjective read_objective(const ConfigNode& node, const MissionProblem& p,
                                     const std::set<std::string>& phases) {
  trajopt::MissionObjective o;
  const ConfigNode* max = node.find("maximise");
  const ConfigNode* min = node.find("minimise");
  if ((max == nullptr) == (min == nullptr)) {
    throw InputError(node.where(), "expected exactly one of maximise: or minimise: (a design "
                                   "variable's name or a trajectory column)");
  }
  o.maximise = max != nullptr;
  const ConfigNode& what = max != nullptr ? *max : *min;
  const std::string name = what.as_string();
  o.design_variable = variable_index(p.nlp.variables, name);
  if (o.design_variable >= 0) {
    const trajopt::DesignVariable& v = p.nlp.variables[static_cast<std::size_t>(o.design_variable)];
    o.scale = trajopt::default_scale(v);
    if (const ConfigNode* s = node.find("scale")) {
      o.scale = s->quantity(p.keys[static_cast<std::size_t>(o.design_variable)].dim);
    }
    if (node.find("at") != nullptr) {
      throw InputError(node.at("at").where(), "a design variable has no instant: drop 'at'");
    }
  } else if (is_range_safety_value(name)) {
    located(what, [&] { check_range_safety_value(name, p.range_safety); });
    o.value = {name, read_whole_run_instant(node), true};
    o.scale = 1.0;
    if (const ConfigNode* s = node.find("scale")) o.scale = column_quantity(*s, name);
  } else {
    located(what, [&] { return sim::column_index(name); });
    o.value.column = name;
    o.value.at = read_instant(node.at("at", "start, end or a phase name"));
    check_phase(o.value.at, phases, node.at("at"));
    o.scale = 1.0;
    if (const ConfigNode* s = node.find("scale")) {
      o.scale = column_quantity(*s, name);
    }
  }
  if (!(o.scale > 0.0)) {
    throw InputError(node.where(), "expected an objective scale > 0");
  }
  return o;
}

void read_constraint(const ConfigNode& node, std::size_t index, MissionProblem& p,
                     const std::set<std::string>& phases) {
  const std::string column = node.at("variable", "a trajectory column, e.g. altitude").as_string();
  const bool derived = is_range_safety_value(column);
  located(node.at("variable"), [&] {
    if (derived) return check_range_safety_value(column, p.range_safety);
    (void)sim::column_index(column);
  });
  const std::string label = node.get_or("name", fmt::format("{}[{}]", column, index));
  const ConfigNode* eq = node.find("equals");
  const ConfigNode* lo = node.find("min");
  const ConfigNode* hi = node.find("max");
  if ((eq != nullptr) + (lo != nullptr) + (hi != nullptr) != 1) {
    throw InputError(node.where(), "expected exactly one of equals:, min: or max:");
  }
  const ConfigNode& bound = eq != nullptr ? *eq : lo != nullptr ? *lo : *hi;
  const trajopt::ConstraintSense sense = eq != nullptr   ? trajopt::ConstraintSense::equal
                                     : lo != nullptr ? trajopt::ConstraintSense::at_least
                                                     : trajopt::ConstraintSense::at_most;
  const double target = column_quantity(bound, column);
  const double tolerance =
      column_quantity(node.at("tolerance", "the acceptable miss, in the column's dimension"),
                      column);
  if (!(tolerance > 0.0)) {
    throw InputError(node.at("tolerance").where(), "expected a tolerance > 0");
  }
  const ConfigNode* scale_node = node.find("scale");
  const double scale = scale_node != nullptr ? column_quantity(*scale_node, column)
                                             : k_default_scale_per_tolerance * tolerance;
  if (!(scale > 0.0)) {
    throw InputError(scale_node->where(), "expected a scale > 0");
  }
  const ConfigNode* at = node.find("at");
  if (derived || at != nullptr) {
    trajopt::TerminalConstraint c;
    c.label = label;
    if (derived) {
      c.value = {column, read_whole_run_instant(node), true};
    } else {
      if (node.find("phases") != nullptr) {
        throw InputError(node.at("phases").where(),
                         "phases: belongs to path constraints (without at:)");
      }
      c.value = {column, read_instant(*at), false};
      check_phase(c.value.at, phases, *at);
    }
    c.sense = sense;
    c.target = target;
    c.scale = scale;
    c.tolerance = tolerance;
    p.nlp.terminal.push_back(c);
    return;
  }
  if (sense == trajopt::ConstraintSense::equal) {
    throw InputError(node.where(), "an equality needs at: (start, end or a phase name); "
                                   "without at: a constraint holds along the path (min or max)");
  }
  trajopt::PathConstraint c;
  c.label = label;
  c.column = column;
  c.sense = sense;
  c.limit = target;
  c.tolerance = tolerance;
  c.scale = scale_node != nullptr ? scale : (target != 0.0 ? std::abs(target) : scale);
  if (const ConfigNode* ph = node.find("phases")) {
    for (const ConfigNode& name : ph->items()) {
      if (phases.count(name.as_string()) == 0) {
        throw InputError(name.where(), "unknown phase '" + name.as_string() + "'");
      }
      c.phases.push_back(name.as_string());
    }
  }
  if (const ConfigNode* f = node.find("functional")) {
    c.constants.a_per_s = f->quantity_or("a", Dim::frequency, c.constants.a_per_s);
    c.constants.b = f->get_or("b", c.constants.b);
    c.constants.c_max = f->get_or("c_max", c.constants.c_max);
    c.constants.c_min = f->get_or("c_min", c.constants.c_min);
  } else {
    // Defaults for xi scaled to order one: samples within ~10 % of the limit weigh most,
    // violations at most exp(10) more; A = 0.1/s makes the integral of order one for a
    // limit approached for ~10 s.
    c.constants = nlp::PathConstraintConstants{0.1, 10.0, 1.0, -1.0};
  }
  p.nlp.path.push_back(c);
}

/// `difference_step`: `study` (the default: each variable's step from a step study at the
/// initial point, nlp/step_study.hpp) or a relative step > 0 for every variable.
void read_difference_step(const ConfigNode* node, trajopt::MissionNlpOptions& o) {
  o.study_difference_steps = true;
  if (node == nullptr) return;
  if (node->is_scalar() && node->as_string() == "study") return;
  o.study_difference_steps = false;
  o.inner.differences.relative_step = node->as_double();
  if (!(o.inner.differences.relative_step > 0.0) || !std::isfinite(o.inner.differences.relative_step)) {
    throw InputError(node->where(), "expected `study` or a relative step > 0");
  }
}

/// Runs `check` (which throws InputError keyed by a name only) and reports its error at
/// `node`, the key the checked name was written at.
template <typename Check>
void check_at(const ConfigNode& node, Check&& check) {
  try {
    std::forward<Check>(check)();
  } catch (const InputError& e) {
    throw InputError(node.where(), e.message());
  }
}

/// The solver's `method` and `minimiser` names, checked where they are written (an unknown
/// name would otherwise surface only when the solve starts, without a line).
void read_solver_names(const ConfigNode& node, trajopt::MissionNlpOptions& o) {
  if (const ConfigNode* method = node.find("method")) {
    o.method = method->as_string();
    check_at(*method, [&] { trajopt::check_method_name(o.method); });
  }
  if (const ConfigNode* minimiser = node.find("minimiser")) {
    o.minimiser = minimiser->as_string();
    check_at(*minimiser, [&] { trajopt::check_minimiser_name(o.minimiser); });
  }
}

void read_solver(const ConfigNode* node, trajopt::MissionNlpOptions& o) {
  if (node == nullptr) return;
  read_solver_names(*node, o);
  o.multipliers.max_outer = node->get_or("max_outer", o.multipliers.max_outer);
  o.multipliers.initial_penalty = node->get_or("initial_penalty", o.multipliers.initial_penalty);
  o.multipliers.penalty_growth = node->get_or("penalty_growth", o.multipliers.penalty_growth);
  o.multipliers.multiplier_tol = node->get_or("multiplier_tol", o.multipliers.multiplier_tol);
  o.multipliers.stationarity_tol =
      node->get_or("stationarity_tol", o.multipliers.stationarity_tol);
  o.multipliers.initial_inner_tol =
      node->get_or("initial_inner_tol", o.multipliers.initial_inner_tol);
  o.multipliers.inner_tol_reduction =
      node->get_or("inner_tol_reduction", o.multipliers.inner_tol_reduction);
  o.multipliers.structured_derivatives =
      node->get_or<bool>("structured_derivatives", o.multipliers.structured_derivatives);
  if (const ConfigNode* m = node->find("initial_multipliers")) {
    o.multipliers.least_squares_start = m->as_one_of({"zero", "least_squares"}) == "least_squares";
  }
  o.max_simulations = node->get_or("max_runs", o.max_simulations);
  o.inner.gradient_tol = node->get_or("gradient_tol", o.inner.gradient_tol);
  o.inner.x_tol = node->get_or("x_tol", o.inner.x_tol);
  o.inner.max_evaluations = node->get_or("max_inner_runs", o.inner.max_evaluations);
  if (const ConfigNode* d = node->find("differences")) {
    o.inner.differences.forward = d->as_one_of({"central", "forward"}) == "forward";
  }
  read_difference_step(node->find("difference_step"), o);
  if (const ConfigNode* d = node->find("derivatives")) {
    o.sensitivities = d->as_one_of({"finite_differences", "sensitivities"}) == "sensitivities";
  }
  o.threads = node->get_or("threads", o.threads);
  if (o.threads < 0) {
    throw InputError(node->at("threads").where(), "expected a thread count >= 0 (0: all)");
  }
  if (o.multipliers.max_outer < 1 || o.max_simulations < 1 || o.inner.max_evaluations < 1) {
    throw InputError(node->where(), "iteration and run budgets must be >= 1");
  }
  if (!(o.multipliers.initial_penalty > 0.0) || !(o.multipliers.penalty_growth > 1.0)) {
    throw InputError(node->where(), "expected initial_penalty > 0 and penalty_growth > 1");
  }
  if (!(o.multipliers.stationarity_tol > 0.0) || !(o.multipliers.initial_inner_tol >= 0.0) ||
      !(o.multipliers.inner_tol_reduction > 0.0 && o.multipliers.inner_tol_reduction <= 1.0)) {
    throw InputError(node->where(),
                     "expected stationarity_tol > 0, initial_inner_tol >= 0 and "
                     "inner_tol_reduction in (0, 1]");
  }
}

/// What a line of the optimised mission adds to the variable's name: nothing for a plain
/// key, else how the key follows the variable.
std::string key_comment(const MissionKeyVariable& v, const DesignKey& k) {
  if (v.mode == KeyMode::value && k.coefficient == 1.0) return "";
  return fmt::format(" ({}{:.17g} x {})", v.mode == KeyMode::offset ? "mission's value + " : "",
                     k.coefficient, "the variable");
}

/// The keys of a variable in summary.json: `key` for one key set to the value, else `keys`
/// (each with its coefficient) and `mode`.
void add_keys(nlohmann::json& var, const MissionKeyVariable& v) {
  if (v.keys.size() == 1 && v.mode == KeyMode::value && v.keys.front().coefficient == 1.0) {
    var["key"] = v.keys.front().key;
    return;
  }
  nlohmann::json keys = nlohmann::json::array();
  for (const DesignKey& k : v.keys) {
    keys.push_back({{"key", k.key}, {"coefficient", k.coefficient}});
  }
  var["keys"] = keys;
  var["mode"] = v.mode == KeyMode::offset ? "offset" : "value";
}

/// The value of mission key `k` of variable `v` for the design value `d` [SI].
double key_value(const MissionKeyVariable& v, const DesignKey& k, double d) {
  return (v.mode == KeyMode::offset ? k.base_si : 0.0) + k.coefficient * d;
}

/// The values of every design key for the design values `values_si`, in the order of
/// key_paths.
std::vector<double> mission_key_values(const std::vector<MissionKeyVariable>& vars,
                                       const std::vector<double>& values_si) {
  std::vector<double> out;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    for (const DesignKey& k : vars[i].keys) out.push_back(key_value(vars[i], k, values_si.at(i)));
  }
  return out;
}

/// Every design key, variable by variable. Throws InputError at the second entry of a key
/// that two entries drive (the last would win silently).
std::vector<std::string> key_paths(const std::vector<MissionKeyVariable>& vars) {
  std::vector<std::string> keys;
  for (const MissionKeyVariable& v : vars) {
    for (const DesignKey& k : v.keys) {
      if (std::find(keys.begin(), keys.end(), k.key) != keys.end()) {
        throw InputError(k.where, "the mission key " + k.key + " is driven twice");
      }
      keys.push_back(k.key);
    }
  }
  return keys;
}

/// The first phase each design variable changes (trajopt::MissionNlp::first_phase): the
/// earliest phase of its keys, -1 when one of them changes the whole mission.
std::vector<int> first_phases(const MissionProblem& p) {
  std::vector<int> out;
  std::size_t key = 0;
  for (const MissionKeyVariable& v : p.keys) {
    long first = std::numeric_limits<long>::max();
    for (std::size_t k = 0; k < v.keys.size(); ++k, ++key) {
      const long phase = p.parameters->phase_of(key);
      first = phase < 0 || first < 0 ? -1 : std::min(first, phase);
    }
    out.push_back(static_cast<int>(first));
  }
  return out;
}

/// The runs of a problem through `parameters` (one thread's handles): whole, and resumed at a
/// phase checkpoint, both with the optimiser's run options.
/// The range-safety values `p` reads (its objective's and constraints'), each once.
std::vector<std::string> derived_names(const MissionProblem& p) {
  std::vector<std::string> names;
  const auto add = [&](const trajopt::RunValue& v) {
    if (v.derived && std::find(names.begin(), names.end(), v.column) == names.end()) {
      names.push_back(v.column);
    }
  };
  if (p.nlp.objective.design_variable < 0) add(p.nlp.objective.value);
  for (const trajopt::TerminalConstraint& c : p.nlp.terminal) add(c.value);
  return names;
}

/// The one phase each design variable changes alone (all its keys below phases[i]): i, or -1
/// (sim::ParameterModels::only_phase).
std::vector<long> only_phases(const MissionProblem& p) {
  std::vector<long> out;
  std::size_t key = 0;
  for (const MissionKeyVariable& v : p.keys) {
    long phase = -2;  // none yet
    for (std::size_t k = 0; k < v.keys.size(); ++k, ++key) {
      const long of = p.parameters->phase_of(key);
      phase = phase == -2 || phase == of ? of : -1;
    }
    out.push_back(phase < 0 ? -1 : phase);
  }
  return out;
}

/// The sensitivity runs of a problem (solver.derivatives: sensitivities) through handles of
/// their own: the design values' missions moved by 1e-5 of each variable's scale.
void add_sensitivities(MissionProblem& p, const ConfigNode& solver) {
  const ConfigNode& key = solver.at("derivatives");
  std::vector<double> steps;
  for (const trajopt::DesignVariable& v : p.nlp.variables) {
    steps.push_back(1e-5 * (v.scale > 0.0 ? v.scale : trajopt::default_scale(v)));
  }
  try {
    (void)trajopt::sensitivity_request(p.nlp);
    sim::check_sensitivity_support(sim::FlightModel(p.parameters->mission()));
  } catch (const InputError& e) {
    // At the file's key; the mission key the refusal names (a phase's) stays in the message.
    const std::string& inner = e.where().key;
    throw InputError(key.where(), inner.empty() || inner == "solver.derivatives"
                                      ? e.message()
                                      : inner + ": " + e.message());
  }
  auto handles = std::make_shared<MissionParameters>(p.mission_tree, key_paths(p.keys),
                                                     p.problem_file.string(), p.shared);
  p.nlp.fly_sensitivities = [handles, keys = p.keys, phases = only_phases(p), steps](
                                const std::vector<double>& values,
                                const sim::SensitivityRunOptions& request) {
    const SensitivityMissions m = sensitivity_missions(
        [&](const std::vector<double>& v) { return handles->apply(mission_key_values(keys, v)); },
        values, steps, phases);
    return sim::fly_sensitivities(*m.nominal, m.parameters, request);
  };
}

/// The problem's runs: each flies the mission with the design values applied, then computes
/// the range-safety values the problem reads (none: nothing more).
trajopt::MissionRuns mission_runs(std::shared_ptr<MissionParameters> parameters,
                                  const std::vector<MissionKeyVariable>& keys,
                                  const sim::RunOptions& options, const MissionProblem& p) {
  const std::vector<std::string> names = derived_names(p);
  const auto pass = std::make_shared<const safety::RangeSafetyConfig>(
      config_for_values(p.range_safety, names));
  trajopt::MissionRuns runs;
  runs.simulate = [parameters, keys, options, names, pass](const std::vector<double>& values) {
    const auto mission = parameters->apply(mission_key_values(keys, values));
    sim::RunResult r = sim::run_mission(sim::FlightModel(mission), options);
    add_range_safety_values(names, *pass, *mission, r);
    return r;
  };
  runs.resume = [parameters, keys, options, names, pass](
                    const std::vector<double>& values, const sim::RunResult& base,
                    std::size_t phase) {
    const auto mission = parameters->apply(mission_key_values(keys, values));
    sim::RunResult r = sim::resume_mission(sim::FlightModel(mission), base, phase, options);
    add_range_safety_values(names, *pass, *mission, r);
    return r;
  };
  return runs;
}

/// Keys of the mission (trajectory NLP) part of a problem file.
constexpr std::string_view k_mission_keys[] = {"mission",     "runs",        "design_variables",
                                               "objective",   "constraints", "solver"};

}  // namespace

bool has_mission_problem(const ConfigNode& root) { return root.has("mission"); }

std::shared_ptr<MissionProblem> read_problem(const ConfigNode& root, const fs::path& problem_file,
                                             int level) {
  root.ignore("name");
  root.ignore("description");
  const bool has_staging = root.has("staging");
  const bool has_mission = has_mission_problem(root);
  if (!has_staging && !has_mission) {
    throw InputError(root.where(),
                     "a problem file needs a staging: section (levels 1 and 2) or a mission: "
                     "part (level 2), see docs/optimization.md");
  }
  if (level == 1 && !has_staging) {
    throw InputError(root.where(), "level 1 needs a staging: section (the mission part is a "
                                   "level-2 problem: use --level 2)");
  }
  std::shared_ptr<MissionProblem> mission;
  if (has_mission && level == 2) {
    mission = load_mission_problem(root, problem_file);
  } else {
    for (std::string_view key : k_mission_keys) root.ignore(key);
  }
  // The keys inside the sections are checked by the final require_all_used, as they are read.
  for (const ConfigNode& entry : root.entries()) {
    if (!entry.used() && entry.name() != "staging") {
      throw InputError(entry.where(),
                       "unknown key '" + entry.name() + "' in a problem file (keys: name, "
                       "description, staging, mission, runs, design_variables, objective, "
                       "constraints, solver)");
    }
  }
  return mission;
}

std::vector<double> key_values(const MissionProblem& problem,
                               const std::vector<double>& values_si) {
  return mission_key_values(problem.keys, values_si);
}

std::shared_ptr<sim::MissionConfig> build_with_values(const MissionProblem& problem,
                                                      const std::vector<double>& values_si) {
  ConfigNode tree = problem.mission_tree;
  const std::vector<std::string> keys = key_paths(problem.keys);
  const std::vector<double> values = key_values(problem, values_si);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const SourceLocation where{problem.problem_file.string(), 0, keys[i]};
    ConfigNode& node = node_at_path(tree, keys[i], where);
    const std::string unit = node.is_scalar() ? exact_si_unit(node.as_string(), node.where()) : "";
    node.merge(ConfigNode::make_scalar(exact_text(values[i], unit), where));
  }
  return build_mission(tree, problem.shared.get());
}

std::shared_ptr<MissionProblem> load_mission_problem(const ConfigNode& root,
                                                     const fs::path& problem_file) {
  auto p = std::make_shared<MissionProblem>();
  p->problem_file = problem_file;
  const ConfigNode& mission_key = root.at("mission", "the mission file to optimise");
  p->mission_file = mission_key.as_path();
  p->mission_tree = load_config(p->mission_file, {}, mission_key.where());

  if (const ConfigNode* runs = root.find("runs")) {
    if (const ConfigNode* dof = runs->find("dof")) {
      p->runs_dof = dof->as_int();
      if (p->runs_dof != 3 && p->runs_dof != 6) {
        throw InputError(dof->where(), "expected 3 or 6");
      }
      node_at_path(p->mission_tree, "simulation.dof", dof->where()).merge(*dof);
    }
    if (const ConfigNode* set = runs->find("set")) {
      for (const ConfigNode& entry : set->entries()) {
        node_at_path(p->mission_tree, entry.name(), entry.where()).merge(entry);
        entry.mark_used();
      }
    }
  }

  const ConfigNode& vars = root.at("design_variables", "a list of design variables");
  if (vars.items().empty()) {
    throw InputError(vars.where(), "expected at least one design variable");
  }
  for (const ConfigNode& v : vars.items()) {
    auto [dv, key] = read_variable(v, p->mission_tree);
    if (variable_index(p->nlp.variables, dv.name) >= 0) {
      throw InputError(v.at("name").where(), "duplicate design variable '" + dv.name + "'");
    }
    p->nlp.variables.push_back(dv);
    p->keys.push_back(key);
  }

  // The design keys as handles on the mission; the phases of the mission, for `at:` and
  // `phases:`, from its build with the initial values (which also checks that every design key
  // is one the mission reads, and leaves the first evaluation nothing to build).
  p->parameters = std::make_shared<MissionParameters>(p->mission_tree, key_paths(p->keys),
                                                      problem_file.string(), p->shared);
  std::vector<double> initial;
  for (const trajopt::DesignVariable& v : p->nlp.variables) initial.push_back(v.initial);
  const std::shared_ptr<const sim::MissionConfig> mission =
      p->parameters->apply(key_values(*p, initial));
  std::set<std::string> phases;
  for (const auto& phase : mission->phases) phases.insert(phase.name);
  p->range_safety = read_range_safety(p->mission_tree);

  p->nlp.objective = read_objective(root.at("objective", "maximise: or minimise:"), *p, phases);
  if (const ConfigNode* cs = root.find("constraints")) {
    std::size_t i = 0;
    for (const ConfigNode& c : cs->items()) read_constraint(c, i++, *p, phases);
  }
  read_solver(root.find("solver"), p->options);

  // The runs keep, between their events, only the columns the path constraints read.
  sim::RunOptions run_options;
  run_options.keep_checkpoints = true;  // runs that differ from phase k on resume there
  run_options.grid_columns.emplace();
  for (const trajopt::PathConstraint& c : p->nlp.path) {
    run_options.grid_columns->push_back(sim::column_index(c.column));
  }
  // The range-safety pass reads the IIP of every row: the runs keep whole rows.
  if (!derived_names(*p).empty()) run_options.grid_columns.reset();
  const trajopt::MissionRuns runs = mission_runs(p->parameters, p->keys, run_options, *p);
  p->nlp.simulate = runs.simulate;
  p->nlp.resume = runs.resume;
  p->nlp.first_phase = first_phases(*p);
  // Another thread's simulation: its own handles on its own copy of the tree, sharing only
  // the read-only models (the US76 grid is built once, under call_once).
  p->nlp.make_simulation = [p = p.get(), run_options]() {
    return mission_runs(std::make_shared<MissionParameters>(p->mission_tree, key_paths(p->keys),
                                                            p->problem_file.string(), p->shared),
                        p->keys, run_options, *p);
  };
  if (p->options.sensitivities) add_sensitivities(*p, root.at("solver"));
  trajopt::validate(p->nlp);
  return p;
}

std::string optimised_mission_text(const MissionProblem& p, const std::vector<double>& values,
                                   const fs::path& dir) {
  const fs::path mission = fs::weakly_canonical(fs::absolute(p.mission_file));
  const fs::path here = fs::weakly_canonical(fs::absolute(dir));
  std::ostringstream out;
  out << "# Optimised by `simspace optimize " << p.problem_file.filename().string()
      << " --level 2`: the mission below with its design keys set to the optimum.\n";
  out << "# Fly it with `simspace run " << (dir / "mission.yaml").string() << "`.\n";
  out << "include: [\"" << fs::relative(mission, here).generic_string() << "\"]\n";
  out << "set:\n";
  for (std::size_t i = 0; i < p.keys.size(); ++i) {
    const MissionKeyVariable& v = p.keys[i];
    for (const DesignKey& k : v.keys) {
      const double value = key_value(v, k, values.at(i));
      out << "  \"" << k.key << "\": " << quantity_text(value, v.dim, k.unit) << "   # "
          << p.nlp.variables[i].name << key_comment(v, k) << "\n";
    }
  }
  return out.str();
}

std::string progress_line(const MissionProblem& p, const trajopt::MissionIterate& it) {
  const trajopt::MissionObjective& o = p.nlp.objective;
  const std::string name =
      o.design_variable >= 0 ? p.nlp.variables[static_cast<std::size_t>(o.design_variable)].name
                             : o.value.column;
  const double shown =
      o.design_variable >= 0
          ? to_display(it.point.objective, p.keys[static_cast<std::size_t>(o.design_variable)].dim)
          : written_objective(p, it.point.objective);
  std::string line =
      fmt::format("  iteration {:3d}  runs {:6d}  {} {:.8g}  violation/tolerance {:.3g}",
                  it.iteration, it.simulations, name, shown, it.point.max_violation);
  if (!it.inner_message.empty()) {
    line += fmt::format("  penalty {:.3g}  inner: {}", it.max_penalty, it.inner_message);
  }
  return line;
}

nlohmann::json write_mission_optimisation(const MissionProblem& p,
                                          const trajopt::MissionNlpResult& r, const fs::path& dir) {
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "mission.yaml");
    out << optimised_mission_text(p, r.values_si, dir);
    if (!out) throw InputError("output", "cannot write " + (dir / "mission.yaml").string());
  }
  // Column labels of constraints.
  std::vector<std::string> constraint_headers;
  for (const trajopt::TerminalConstraint& c : p.nlp.terminal) {
    constraint_headers.push_back(c.label + " [" + column_unit_text(c.value.column) + "]");
  }
  for (const trajopt::PathConstraint& c : p.nlp.path) {
    constraint_headers.push_back(c.label + "_functional [1]");
  }
  {
    std::ofstream out(dir / "history.csv");
    out << "iteration [1],runs [1],objective,violation_over_tolerance [1]";
    for (std::size_t i = 0; i < p.keys.size(); ++i) {
      out << "," << p.nlp.variables[i].name << " [" << unit_label(p.keys[i].dim) << "]";
    }
    for (const std::string& h : constraint_headers) out << "," << h;
    out << "\n";
    for (const trajopt::MissionIterate& it : r.iterations) {
      out << it.iteration << "," << it.simulations << ","
          << fmt::format("{:.12g}", written_objective(p, it.point.objective)) << ","
          << fmt::format("{:.6g}", it.point.max_violation);
      for (std::size_t i = 0; i < p.keys.size(); ++i) {
        out << "," << fmt::format("{:.12g}", to_display(it.point.values_si[i], p.keys[i].dim));
      }
      for (std::size_t k = 0; k < it.point.constraints.size(); ++k) {
        const double c = it.point.constraints[k];
        const bool terminal = k < p.nlp.terminal.size();  // then path functionals (plain numbers)
        out << ","
            << fmt::format("{:.12g}", terminal ? written(p.nlp.terminal[k].value.column, c) : c);
      }
      out << "\n";
    }
  }
  // The optimiser's runs keep whole rows only at events; the optimum is flown once more for
  // the written trajectory and summary.
  const sim::FlightModel optimum_model(p.parameters->apply(key_values(p, r.values_si)));
  const sim::RunResult optimum_run = sim::run_mission(optimum_model);
  {
    std::ofstream out(dir / "trajectory.csv");
    write_trajectory_csv(optimum_run.trajectory, out);
  }

  nlohmann::json j;
  j["problem"] = p.problem_file.string();
  j["mission"] = p.mission_file.string();
  j["level"] = 2;
  j["method"] = p.options.method == "multipliers"
                    ? "method of multipliers, inner " + p.options.minimiser
                    : p.options.method;
  j["converged"] = r.converged;
  j["message"] = r.message;
  // The optimum's own flight: an optimum whose mission does not complete is no answer.
  j["flight_status"] = sim::to_string(optimum_run.status);
  j["flight_message"] = optimum_run.message;
  j["runs"] = r.simulations;
  j["wall_time_s"] = r.wall_time_s;
  j["outer_iterations"] = r.nlp.outer;
  j["max_violation_over_tolerance"] = r.best.max_violation;
  nlohmann::json vars = nlohmann::json::array();
  for (std::size_t i = 0; i < p.keys.size(); ++i) {
    const trajopt::DesignVariable& v = p.nlp.variables[i];
    const Dimension& d = p.keys[i].dim;
    nlohmann::json var = {{"name", v.name},
                          {"unit", unit_label(d)},
                    {"initial", to_display(v.initial, d)},
                    {"optimum", to_display(r.values_si[i], d)},
                    {"lower", to_display(v.lower, d)},
                          {"upper", to_display(v.upper, d)},
                          {"difference_step", to_display(r.difference_steps_si.at(i), d)}};
    add_keys(var, p.keys[i]);
    vars.push_back(var);
  }
  j["design_variables"] = vars;
  j["step_study_runs"] = r.step_study_simulations;
  j["resumed_runs"] = r.resumed_simulations;
  j["derivatives"] = p.options.sensitivities ? "sensitivities" : "finite_differences";
  j["sensitivity_runs"] = r.sensitivity_runs;
  const trajopt::MissionObjective& o = p.nlp.objective;
  j["objective"] = {
      {"sense", o.maximise ? "maximise" : "minimise"},
      {"name", o.design_variable >= 0 ? p.nlp.variables[static_cast<std::size_t>(o.design_variable)].name
                                      : o.value.column},
      {"initial", written_objective(p, r.iterations.empty()
                                           ? r.best.objective
                                           : r.iterations.front().point.objective)},
      {"optimum", written_objective(p, r.best.objective)}};
  nlohmann::json cons = nlohmann::json::array();
  const auto sense_text = [](trajopt::ConstraintSense s) {
    using trajopt::ConstraintSense;
    return s == ConstraintSense::equal ? "equals" : s == ConstraintSense::at_least ? "min" : "max";
  };
  for (std::size_t k = 0; k < p.nlp.terminal.size(); ++k) {
    const trajopt::TerminalConstraint& c = p.nlp.terminal[k];
    const double v = r.best.constraints.at(k);
    const double miss = trajopt::terminal_violation(c, v);
    const std::string& col = c.value.column;
    cons.push_back({{"name", c.label}, {"variable", col}, {"unit", column_unit_text(col)},
                    {sense_text(c.sense), written(col, c.target)}, {"value", written(col, v)},
                    {"tolerance", written(col, c.tolerance)}, {"met", miss <= c.tolerance}});
  }
  for (std::size_t k = 0; k < p.nlp.path.size(); ++k) {
    const trajopt::PathConstraint& c = p.nlp.path[k];
    const double extreme = trajopt::path_extreme(optimum_run, c);
    const double excess =
        c.sense == trajopt::ConstraintSense::at_most ? extreme - c.limit : c.limit - extreme;
    const std::string& col = c.column;
    cons.push_back({{"name", c.label}, {"variable", col}, {"unit", column_unit_text(col)},
                    {"path", true}, {sense_text(c.sense), written(col, c.limit)},
                    {"extreme", written(col, extreme)},
                    {"functional", r.best.constraints.at(p.nlp.terminal.size() + k)},
                    {"tolerance", written(col, c.tolerance)}, {"met", excess <= c.tolerance}});
  }
  j["constraints"] = cons;
  j["equality_multipliers"] = std::vector<double>(r.nlp.equality_multipliers.data(),
                                                  r.nlp.equality_multipliers.data() +
                                                      r.nlp.equality_multipliers.size());
  j["inequality_multipliers"] = std::vector<double>(r.nlp.inequality_multipliers.data(),
                                                    r.nlp.inequality_multipliers.data() +
                                                        r.nlp.inequality_multipliers.size());
  j["optimum_run"] = run_summary(optimum_model.mission(), optimum_run);
  std::ofstream out(dir / "summary.json");
  out << json_text(j) << "\n";
  return j;
}

}  // namespace simspace::io
