#include "simspace/daveml/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "simspace/daveml/document_reader.hpp"

namespace simspace::daveml {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_inf = std::numeric_limits<double>::infinity();

/// A MathML operator of a fixed arity, and the instruction it becomes.
struct FixedOp {
  std::string_view name;
  std::size_t arity;
  OpCode code;
};

constexpr std::array<FixedOp, 23> k_fixed_ops{{
    {"divide", 2, OpCode::div},  {"quotient", 2, OpCode::quotient},
    {"rem", 2, OpCode::rem},     {"lt", 2, OpCode::lt},
    {"gt", 2, OpCode::gt},       {"leq", 2, OpCode::le},
    {"geq", 2, OpCode::ge},      {"eq", 2, OpCode::eq},
    {"neq", 2, OpCode::ne},      {"power", 2, OpCode::pow},
    {"abs", 1, OpCode::abs},     {"sqrt", 1, OpCode::sqrt},
    {"sin", 1, OpCode::sin},     {"cos", 1, OpCode::cos},
    {"tan", 1, OpCode::tan},     {"arcsin", 1, OpCode::asin},
    {"arccos", 1, OpCode::acos}, {"exp", 1, OpCode::exp},
    {"ln", 1, OpCode::ln},       {"log", 1, OpCode::log10},
    {"floor", 1, OpCode::floor}, {"ceiling", 1, OpCode::ceil},
    {"not", 1, OpCode::not_},
}};

/// Operators folded left over any number (>= min_args) of operands.
struct ChainOp {
  std::string_view name;
  std::size_t min_args;
  OpCode code;
};

constexpr std::array<ChainOp, 6> k_chain_ops{{
    {"plus", 1, OpCode::add},
    {"times", 1, OpCode::mul},
    {"min", 1, OpCode::min},
    {"max", 1, OpCode::max},
    {"and", 2, OpCode::and_},
    {"or", 2, OpCode::or_},
}};

interp::Method method_of(const IndependentVarRef& ref) {
  if (ref.interpolation == "linear") return interp::Method::linear;
  if (ref.interpolation == "floor") return interp::Method::step;
  throw InputError(ref.where, "interpolationType '" + ref.interpolation +
                                  "' is not supported (linear or floor)");
}

/// Turns a document into a program: see Model::compile.
class Compiler {
 public:
  Compiler(const Document& doc, Program& program, std::vector<Variable>& variables,
           std::unordered_map<std::string, std::size_t>& index)
      : doc_(doc), program_(program), variables_(variables), index_(index) {}

  void compile() {
    index_variables();
    attach_definitions();
    std::vector<int> state(variables_.size(), 0);
    std::vector<std::size_t> path;
    for (std::size_t v = 0; v < variables_.size(); ++v) visit(v, state, path);
    for (const std::size_t v : order_) emit_definition(v);
  }

 private:
  struct Definition {
    const Expression* calculation = nullptr;
    const FunctionDef* function = nullptr;
  };

  void index_variables() {
    for (const VariableDef& def : doc_.variables) {
      if (index_.count(def.var_id) != 0) {
        throw InputError(def.where, "varID '" + def.var_id + "' is defined twice");
      }
      index_.emplace(def.var_id, variables_.size());
      const bool computed = def.calculation.has_value();
      variables_.push_back(Variable{def.var_id, def.name, def.units,
                                    program_.add_slot(def.initial_value.value_or(k_nan)), false,
                                    computed, def.where});
    }
    defs_.resize(variables_.size());
    for (std::size_t v = 0; v < variables_.size(); ++v) {
      if (doc_.variables[v].calculation) defs_[v].calculation = &*doc_.variables[v].calculation;
    }
  }

  std::size_t lookup(const std::string& var_id, const SourceLocation& where) const {
    const auto it = index_.find(var_id);
    if (it == index_.end()) throw InputError(where, "unknown varID '" + var_id + "'");
    return it->second;
  }

  void attach_definitions() {
    for (const FunctionDef& f : doc_.functions) {
      const std::size_t v = lookup(f.dependent_var_id, f.where);
      if (defs_[v].calculation != nullptr || defs_[v].function != nullptr) {
        throw InputError(f.where, "variable '" + f.dependent_var_id +
                                      "' is already computed by a calculation or a function");
      }
      defs_[v].function = &f;
      variables_[v].computed = true;
      for (const IndependentVarRef& ref : f.independent) (void)lookup(ref.var_id, ref.where);
    }
    for (std::size_t v = 0; v < variables_.size(); ++v) {
      variables_[v].free_input = !variables_[v].computed && !doc_.variables[v].initial_value;
    }
  }

  void collect(const Expression& e, std::vector<std::size_t>& out) const {
    if (e.kind == Expression::Kind::variable) out.push_back(lookup(e.name, e.where));
    for (const Expression& a : e.args) collect(a, out);
  }

  std::vector<std::size_t> dependencies(std::size_t v) const {
    std::vector<std::size_t> deps;
    if (defs_[v].calculation != nullptr) collect(*defs_[v].calculation, deps);
    if (defs_[v].function != nullptr) {
      for (const IndependentVarRef& ref : defs_[v].function->independent) {
        deps.push_back(lookup(ref.var_id, ref.where));
      }
    }
    return deps;
  }

  /// Depth-first topological order; state 0 unvisited, 1 on the path, 2 done.
  void visit(std::size_t v, std::vector<int>& state, std::vector<std::size_t>& path) {
    if (state[v] == 2) return;
    if (state[v] == 1) {
      std::string cycle;
      bool in = false;
      for (const std::size_t p : path) {
        in = in || p == v;
        if (in) cycle += variables_[p].var_id + " -> ";
      }
      throw InputError(variables_[v].where, "a cycle of varIDs: " + cycle + variables_[v].var_id);
    }
    state[v] = 1;
    path.push_back(v);
    for (const std::size_t d : dependencies(v)) visit(d, state, path);
    path.pop_back();
    state[v] = 2;
    if (variables_[v].computed) order_.push_back(v);
  }

  /// The slot of `code` applied to slots a, b, c: every slot is written once, before it is
  /// read, so an instruction already emitted with the same operands is reused.
  std::uint32_t op(OpCode code, std::uint32_t a, std::uint32_t b = 0, std::uint32_t c = 0) {
    const auto key = std::make_tuple(code, a, b, c);
    if (const auto it = computed_.find(key); it != computed_.end()) return it->second;
    const std::uint32_t dst = program_.add_slot(k_nan);
    program_.add(Instruction{code, dst, {a, b, c}, 0});
    computed_.emplace(key, dst);
    return dst;
  }

  /// One slot per distinct constant.
  std::uint32_t constant(double value) {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    if (const auto it = constants_.find(bits); it != constants_.end()) return it->second;
    const std::uint32_t slot = program_.add_slot(value);
    constants_.emplace(bits, slot);
    return slot;
  }

  /// A calculated variable becomes the slot of its expression's result (no copy): the
  /// expressions that read it are emitted after it and take its slot then.
  void emit_definition(std::size_t v) {
    if (defs_[v].function != nullptr) {
      emit_function(*defs_[v].function, variables_[v].slot);
      return;
    }
    variables_[v].slot = emit(*defs_[v].calculation);
  }

  std::uint32_t emit(const Expression& e) {
    switch (e.kind) {
      case Expression::Kind::number:
        return constant(e.value);
      case Expression::Kind::variable:
        return variables_[lookup(e.name, e.where)].slot;
      case Expression::Kind::piecewise:
        return emit_piecewise(e);
      case Expression::Kind::apply:
        break;
    }
    return emit_apply(e);
  }

  std::uint32_t emit_piecewise(const Expression& e) {
    std::size_t n = e.args.size();
    std::uint32_t acc = e.has_otherwise ? emit(e.args[--n]) : constant(k_nan);
    for (std::size_t k = n; k >= 2; k -= 2) {
      const std::uint32_t value = emit(e.args[k - 2]);
      const std::uint32_t condition = emit(e.args[k - 1]);
      acc = op(OpCode::select, condition, value, acc);
    }
    return acc;
  }

  [[noreturn]] void arity_error(const Expression& e, const std::string& expected) const {
    throw InputError(
        e.where, fmt::format("<{}/> takes {}, got {} operand(s)", e.op, expected, e.args.size()));
  }

  std::uint32_t emit_apply(const Expression& e) {
    const std::size_t n = e.args.size();
    for (const ChainOp& c : k_chain_ops) {
      if (c.name != e.op) continue;
      if (n < c.min_args) arity_error(e, fmt::format("at least {}", c.min_args));
      std::uint32_t acc = emit(e.args[0]);
      if (n == 1) return op(OpCode::copy, acc);
      for (std::size_t k = 1; k < n; ++k) acc = op(c.code, acc, emit(e.args[k]));
      return acc;
    }
    if (e.op == "minus") {
      if (n == 1) return op(OpCode::neg, emit(e.args[0]));
      if (n == 2) return op(OpCode::sub, emit(e.args[0]), emit(e.args[1]));
      arity_error(e, "1 or 2");
    }
    if (e.op == "arctan") {
      if (n == 1) return op(OpCode::atan, emit(e.args[0]));
      if (n == 2) return op(OpCode::atan2, emit(e.args[0]), emit(e.args[1]));
      arity_error(e, "1 (atan) or 2 (atan2 of y, x)");
    }
    // Squares and square roots are common (alpha_total from alpha and beta): exact and cheap.
    if (e.op == "power" && n == 2 && e.args[1].kind == Expression::Kind::number) {
      const double p = e.args[1].value;
      if (p == 1.0) return op(OpCode::copy, emit(e.args[0]));
      if (p == 2.0) {
        const std::uint32_t base = emit(e.args[0]);
        return op(OpCode::mul, base, base);
      }
      if (p == 0.5) return op(OpCode::sqrt, emit(e.args[0]));
    }
    for (const FixedOp& f : k_fixed_ops) {
      if (f.name != e.op) continue;
      if (n != f.arity) arity_error(e, std::to_string(f.arity));
      const std::uint32_t a = emit(e.args[0]);
      return op(f.code, a, f.arity == 2 ? emit(e.args[1]) : 0);
    }
    throw InputError(e.where, "unknown MathML operator <" + e.op + "/>");
  }

  const BreakpointDef& breakpoints(const std::string& bp_id, const SourceLocation& where) const {
    for (const BreakpointDef& b : doc_.breakpoints) {
      if (b.bp_id == bp_id) return b;
    }
    throw InputError(where, "unknown breakpoint set (bpID) '" + bp_id + "'");
  }

  const GriddedTableDef& table_of(const FunctionDef& f) const {
    if (f.inline_table) return *f.inline_table;
    for (const GriddedTableDef& t : doc_.tables) {
      if (t.gt_id == f.table_ref) return t;
    }
    throw InputError(f.where, "unknown gridded table (gtID) '" + f.table_ref + "'");
  }

  /// The axis of one independent variable, and the slot holding its (limited) coordinate.
  std::pair<interp::Axis, std::uint32_t> axis(const IndependentVarRef& ref, std::vector<double> bps,
                                              const std::string& units) {
    double lo = ref.min.value_or(-k_inf);
    double hi = ref.max.value_or(k_inf);
    if (!ref.extrapolate_below) lo = std::max(lo, bps.front());
    if (!ref.extrapolate_above) hi = std::min(hi, bps.back());
    std::uint32_t x = variables_[lookup(ref.var_id, ref.where)].slot;
    if (std::isfinite(lo) || std::isfinite(hi)) {
      x = op(OpCode::clamp, x, constant(lo), constant(hi));
    }
    const bool linear = ref.extrapolate_below || ref.extrapolate_above;
    return {interp::Axis{ref.var_id, units, std::move(bps),
                         linear ? interp::Extrapolation::linear : interp::Extrapolation::clamp},
            x};
  }

  void emit_function(const FunctionDef& f, std::uint32_t dst);

  const Document& doc_;
  Program& program_;
  std::vector<Variable>& variables_;
  std::unordered_map<std::string, std::size_t>& index_;
  std::vector<Definition> defs_;
  std::vector<std::size_t> order_;
  std::map<std::tuple<OpCode, std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t>
      computed_;
  std::unordered_map<std::uint64_t, std::uint32_t> constants_;
};

template <std::size_t N>
std::uint32_t add_table(Program& program, const std::string& name, std::vector<interp::Axis>& axes,
                        std::vector<double> data, const std::vector<interp::Method>& methods) {
  std::array<interp::Axis, N> a;
  std::array<interp::Method, N> m;
  for (std::size_t k = 0; k < N; ++k) {
    a[k] = std::move(axes[k]);
    m[k] = methods[k];
  }
  return program.add_table(interp::Table<N>(name, std::move(a), std::move(data), m));
}

void Compiler::emit_function(const FunctionDef& f, std::uint32_t dst) {
  const bool simple = !f.independent_points.empty() || !f.dependent_points.empty();
  const GriddedTableDef* table = simple ? nullptr : &table_of(f);
  const SourceLocation& where = simple ? f.where : table->where;
  const std::size_t n = simple ? 1 : table->bp_ids.size();
  if (f.independent.size() != n) {
    throw InputError(f.where, fmt::format("the function has {} independentVarRef(s) but its "
                                          "table has {} breakpoint set(s)",
                                          f.independent.size(), n));
  }
  if (n > 3) throw InputError(where, "tables of more than 3 dimensions are not supported");
  std::vector<interp::Axis> axes;
  std::vector<interp::Method> methods;
  std::array<std::uint32_t, 3> args{};
  std::size_t expected = 1;
  for (std::size_t k = 0; k < n; ++k) {
    const BreakpointDef* bp = simple ? nullptr : &breakpoints(table->bp_ids[k], where);
    std::vector<double> values = simple ? f.independent_points : bp->values;
    expected *= values.size();
    auto [ax, slot] = axis(f.independent[k], std::move(values), simple ? "" : bp->units);
    axes.push_back(std::move(ax));
    args[k] = slot;
    methods.push_back(method_of(f.independent[k]));
  }
  std::vector<double> data = simple ? f.dependent_points : table->data;
  if (data.size() != expected) {
    throw InputError(where, fmt::format("the table has {} value(s) but its breakpoints make {}",
                                        data.size(), expected));
  }
  const std::string name = f.name.empty() ? f.dependent_var_id : f.name;
  const auto build = [&]() -> Instruction {
    switch (n) {
      case 1:
        return {OpCode::table1, dst, args, add_table<1>(program_, name, axes, data, methods)};
      case 2:
        return {OpCode::table2, dst, args, add_table<2>(program_, name, axes, data, methods)};
      default:
        return {OpCode::table3, dst, args, add_table<3>(program_, name, axes, data, methods)};
    }
  };
  try {
    program_.add(build());
  } catch (const InputError& e) {
    throw InputError(where, e.message());
  }
}

}  // namespace

Model Model::load(const std::filesystem::path& file, const SourceLocation& named_at) {
  return compile(read_document(file, named_at));
}

Model Model::compile(Document document) {
  Model m;
  m.file_ = document.file;
  m.header_ = document.header;
  Compiler(document, m.program_, m.variables_, m.index_).compile();
  m.verify(document.check_shots);
  m.check_shots_ = document.check_shots.size();
  return m;
}

const Variable* Model::find(std::string_view var_id) const {
  const auto it = index_.find(std::string(var_id));
  return it == index_.end() ? nullptr : &variables_[it->second];
}

std::vector<double> Model::evaluate(
    std::span<const std::pair<std::uint32_t, double>> inputs) const {
  std::vector<double> slots(program_.slot_count());
  program_.reset(slots);
  for (const auto& [slot, value] : inputs) slots.at(slot) = value;
  program_.run(slots);
  return slots;
}

namespace {

/// The variable a check signal names: by varID, else by its name attribute.
const Variable& signal_variable(const Model& model, const CheckSignal& s) {
  if (const Variable* v = model.find(s.var_id)) return *v;
  for (const Variable& v : model.variables()) {
    if (v.name == s.var_id) return v;
  }
  throw InputError(s.where, "the check case names an unknown variable '" + s.var_id + "'");
}

}  // namespace

void Model::verify(const std::vector<CheckShot>& shots) const {
  for (const CheckShot& shot : shots) {
    std::vector<std::pair<std::uint32_t, double>> inputs;
    for (const CheckSignal& s : shot.inputs) {
      const Variable& v = signal_variable(*this, s);
      if (v.computed) {
        throw InputError(s.where, "check case '" + shot.name + "' sets '" + v.var_id +
                                      "', which the model computes");
      }
      inputs.emplace_back(v.slot, s.value);
    }
    const std::vector<double> slots = evaluate(inputs);
    for (const CheckSignal& s : shot.outputs) {
      const Variable& v = signal_variable(*this, s);
      const double got = slots[v.slot];
      const double tol = s.tolerance.value_or(k_default_check_tolerance);
      if (!(std::abs(got - s.value) <= tol)) {
        throw InputError(s.where, fmt::format("check case '{}' fails: {} = {} ({}), expected {} "
                                              "within {}",
                                              shot.name, v.var_id, got, v.units, s.value, tol));
      }
    }
  }
}

}  // namespace simspace::daveml
