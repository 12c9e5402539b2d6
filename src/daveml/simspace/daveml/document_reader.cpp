#include "simspace/daveml/document_reader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <pugixml.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "simspace/core/input_file.hpp"
namespace simspace::daveml {
namespace {

/// MathML operators a calculation may apply (their arity is checked when compiling).
constexpr std::array<std::string_view, 31> k_operators{
    "plus",  "minus",   "times",  "divide", "power",  "abs",      "sqrt", "sin",
    "cos",   "tan",     "arcsin", "arccos", "arctan", "exp",      "ln",   "log",
    "floor", "ceiling", "min",    "max",    "lt",     "gt",       "leq",  "geq",
    "eq",    "neq",     "and",    "or",     "not",    "quotient", "rem"};

/// The element name without a namespace prefix ("mathml2:apply" -> "apply").
std::string_view local_name(const pugi::xml_node& node) {
  const std::string_view name = node.name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

/// Whitespace runs collapsed to one space (descriptions span indented lines).
std::string collapsed(std::string_view text) {
  std::string out;
  bool space = false;
  for (const char c : trimmed(text)) {
    const bool ws = c == ' ' || c == '\t' || c == '\r' || c == '\n';
    if (ws && !space) out += ' ';
    if (!ws) out += c;
    space = ws;
  }
  return out;
}

/// The text of the XML: kept to turn pugixml's byte offsets into lines.
class Source {
 public:
  Source(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text_.size(); ++i) {
      if (text_[i] == '\n') line_starts_.push_back(i + 1);
    }
  }
  const std::string& text() const { return text_; }
  const std::string& file() const { return file_; }

  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(),
                                     static_cast<std::size_t>(offset));
    return static_cast<int>(it - line_starts_.begin());
  }
  /// The location of `node`, with the element path `key`.
  SourceLocation at(const pugi::xml_node& node, const std::string& key) const {
    return SourceLocation{file_, line_of(node.offset_debug()), key};
  }
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& key,
                         const std::string& message) const {
    throw InputError(at(node, key), message);
  }

 private:
  std::string text_;
  std::string file_;
  std::vector<std::size_t> line_starts_;
};

/// An element path one level down: "variableDef[CL]" + "calculation".
std::string child_key(const std::string& key, std::string_view child) {
  return key.empty() ? std::string(child) : key + "." + std::string(child);
}

double parse_number(const Source& src, const pugi::xml_node& node, const std::string& key,
                    std::string_view text) {
  const std::string s = trimmed(text);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(value)) {
    src.fail(node, key, "expected a number, got '" + s + "'");
  }
  return value;
}

/// A list of numbers separated by commas and/or whitespace (bpVals, dataTable).
std::vector<double> parse_numbers(const Source& src, const pugi::xml_node& node,
                                  const std::string& key) {
  std::string text;
  for (const pugi::xml_node& part : node.children()) {
    if (part.type() == pugi::node_pcdata || part.type() == pugi::node_cdata) text += part.value();
    text += ' ';
  }
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    values.push_back(parse_number(src, node, key, token));
  }
  return values;
}

std::string required_attribute(const Source& src, const pugi::xml_node& node,
                               const std::string& key, const char* attribute) {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a || trimmed(a.value()).empty()) {
    src.fail(node, key, std::string("missing the attribute '") + attribute + "'");
  }
  return trimmed(a.value());
}

std::optional<double> optional_number(const Source& src, const pugi::xml_node& node,
                                      const std::string& key, const char* attribute) {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return std::nullopt;
  return parse_number(src, node, key + "@" + attribute, a.value());
}

/// The first element child called `name` (ignoring namespace prefixes), or an empty node.
pugi::xml_node child_named(const pugi::xml_node& node, std::string_view name) {
  for (const pugi::xml_node& c : node.children()) {
    if (c.type() == pugi::node_element && local_name(c) == name) return c;
  }
  return {};
}

std::vector<pugi::xml_node> element_children(const pugi::xml_node& node) {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node& c : node.children()) {
    if (c.type() == pugi::node_element) out.push_back(c);
  }
  return out;
}

Expression read_expression(const Source& src, const pugi::xml_node& node, const std::string& key);

Expression node_of(Expression::Kind kind, SourceLocation where) {
  Expression e;
  e.kind = kind;
  e.where = std::move(where);
  return e;
}

Expression read_piecewise(const Source& src, const pugi::xml_node& node, const std::string& key) {
  Expression e = node_of(Expression::Kind::piecewise, src.at(node, key));
  for (const pugi::xml_node& part : element_children(node)) {
    const std::string_view what = local_name(part);
    const std::string part_key = child_key(key, what);
    const std::vector<pugi::xml_node> kids = element_children(part);
    if (what == "piece" && kids.size() == 2 && !e.has_otherwise) {
      e.args.push_back(read_expression(src, kids[0], part_key));
      e.args.push_back(read_expression(src, kids[1], part_key));
    } else if (what == "otherwise" && kids.size() == 1 && !e.has_otherwise) {
      e.args.push_back(read_expression(src, kids[0], part_key));
      e.has_otherwise = true;
    } else {
      src.fail(part, part_key,
               "a piecewise holds pieces (a value and a condition) and at most one final "
               "otherwise (a value)");
    }
  }
  if (e.args.empty()) src.fail(node, key, "a piecewise without pieces");
  return e;
}

Expression read_apply(const Source& src, const pugi::xml_node& node, const std::string& key) {
  const std::vector<pugi::xml_node> kids = element_children(node);
  if (kids.empty()) src.fail(node, key, "an apply without an operator");
  // DAVE-ML files wrap a piecewise in an apply.
  if (kids.size() == 1 && local_name(kids[0]) == "piecewise") {
    return read_piecewise(src, kids[0], child_key(key, "piecewise"));
  }
  const std::string op(local_name(kids[0]));
  const std::string op_key = child_key(key, op);
  if (std::find(k_operators.begin(), k_operators.end(), op) == k_operators.end()) {
    src.fail(kids[0], op_key,
             "unknown MathML operator <" + op +
                 "/> (docs/dave-ml.md lists "
                 "the supported ones)");
  }
  Expression e = node_of(Expression::Kind::apply, src.at(kids[0], op_key));
  e.op = op;
  for (std::size_t i = 1; i < kids.size(); ++i) {
    e.args.push_back(read_expression(src, kids[i], op_key));
  }
  return e;
}

Expression read_expression(const Source& src, const pugi::xml_node& node, const std::string& key) {
  const std::string_view what = local_name(node);
  const std::string k = child_key(key, what);
  const auto number = [&](double v) {
    Expression e = node_of(Expression::Kind::number, src.at(node, k));
    e.value = v;
    return e;
  };
  if (what == "apply") return read_apply(src, node, k);
  if (what == "piecewise") return read_piecewise(src, node, k);
  if (what == "ci") {
    const std::string name = trimmed(node.child_value());
    if (name.empty()) src.fail(node, k, "an empty <ci>");
    Expression e = node_of(Expression::Kind::variable, src.at(node, k));
    e.name = name;
    return e;
  }
  if (what == "cn") return number(parse_number(src, node, k, node.child_value()));
  if (what == "pi") return number(std::numbers::pi);
  if (what == "exponentiale") return number(std::numbers::e);
  if (what == "true") return number(1.0);
  if (what == "false") return number(0.0);
  src.fail(node, k,
           "unknown MathML element <" + std::string(what) +
               "> (docs/dave-ml.md lists the supported ones)");
}

VariableDef read_variable(const Source& src, const pugi::xml_node& node) {
  VariableDef v;
  v.var_id = required_attribute(src, node, "variableDef", "varID");
  const std::string key = "variableDef[" + v.var_id + "]";
  v.where = src.at(node, key);
  v.name = trimmed(node.attribute("name").value());
  if (!node.attribute("units")) src.fail(node, key, "missing the attribute 'units'");
  v.units = trimmed(node.attribute("units").value());
  v.initial_value = optional_number(src, node, key, "initialValue");
  v.is_input = static_cast<bool>(child_named(node, "isInput"));
  v.is_output = static_cast<bool>(child_named(node, "isOutput"));
  if (const pugi::xml_node calc = child_named(node, "calculation")) {
    const std::string calc_key = key + ".calculation";
    const pugi::xml_node math = child_named(calc, "math");
    const std::vector<pugi::xml_node> kids =
        math ? element_children(math) : std::vector<pugi::xml_node>{};
    if (kids.size() != 1) src.fail(calc, calc_key, "expected one <math> holding one expression");
    v.calculation = read_expression(src, kids[0], calc_key + ".math");
  }
  return v;
}

BreakpointDef read_breakpoint(const Source& src, const pugi::xml_node& node) {
  BreakpointDef b;
  b.bp_id = required_attribute(src, node, "breakpointDef", "bpID");
  const std::string key = "breakpointDef[" + b.bp_id + "]";
  b.where = src.at(node, key);
  b.units = trimmed(node.attribute("units").value());
  const pugi::xml_node vals = child_named(node, "bpVals");
  if (!vals) src.fail(node, key, "missing <bpVals>");
  b.values = parse_numbers(src, vals, key + ".bpVals");
  if (b.values.empty()) src.fail(vals, key + ".bpVals", "no breakpoints");
  for (std::size_t i = 1; i < b.values.size(); ++i) {
    if (!(b.values[i] > b.values[i - 1])) {
      src.fail(vals, key + ".bpVals", "breakpoints must be strictly increasing");
    }
  }
  return b;
}

GriddedTableDef read_gridded_table(const Source& src, const pugi::xml_node& node,
                                   const std::string& parent_key) {
  GriddedTableDef t;
  t.gt_id = trimmed(node.attribute("gtID").value());
  const std::string key =
      parent_key.empty() ? "griddedTableDef[" + t.gt_id + "]" : parent_key + ".griddedTableDef";
  t.where = src.at(node, key);
  const pugi::xml_node refs = child_named(node, "breakpointRefs");
  if (!refs) src.fail(node, key, "missing <breakpointRefs>");
  for (const pugi::xml_node& r : element_children(refs)) {
    t.bp_ids.push_back(required_attribute(src, r, key + ".breakpointRefs.bpRef", "bpID"));
  }
  if (t.bp_ids.empty()) src.fail(refs, key + ".breakpointRefs", "no <bpRef>");
  const pugi::xml_node data = child_named(node, "dataTable");
  if (!data) src.fail(node, key, "missing <dataTable>");
  t.data = parse_numbers(src, data, key + ".dataTable");
  return t;
}

IndependentVarRef read_independent(const Source& src, const pugi::xml_node& node,
                                   const std::string& key) {
  IndependentVarRef r;
  r.var_id = required_attribute(src, node, key, "varID");
  const std::string k = key + "[" + r.var_id + "]";
  r.where = src.at(node, k);
  r.min = optional_number(src, node, k, "min");
  r.max = optional_number(src, node, k, "max");
  const std::string extrapolate = trimmed(node.attribute("extrapolate").value());
  if (extrapolate != "" && extrapolate != "neither" && extrapolate != "min" &&
      extrapolate != "max" && extrapolate != "both") {
    src.fail(node, k + "@extrapolate",
             "extrapolate must be neither, min, max or both, got '" + extrapolate + "'");
  }
  r.extrapolate_below = extrapolate == "min" || extrapolate == "both";
  r.extrapolate_above = extrapolate == "max" || extrapolate == "both";
  if (const pugi::xml_attribute a = node.attribute("interpolationType")) {
    r.interpolation = trimmed(a.value());
  }
  return r;
}

void read_function_table(const Source& src, const pugi::xml_node& defn, const std::string& key,
                         FunctionDef& f) {
  for (const pugi::xml_node& c : element_children(defn)) {
    const std::string_view what = local_name(c);
    if (what == "griddedTableRef") {
      f.table_ref = required_attribute(src, c, key + ".griddedTableRef", "gtID");
    } else if (what == "griddedTableDef") {
      f.inline_table = read_gridded_table(src, c, key);
    } else if (what == "ungriddedTableDef" || what == "ungriddedTableRef") {
      src.fail(c, key + "." + std::string(what),
               "ungridded tables are not supported (docs/dave-ml.md); grid the data");
    } else {
      src.fail(c, key + "." + std::string(what), "unexpected element in a functionDefn");
    }
  }
  if (f.table_ref.empty() && !f.inline_table) src.fail(defn, key, "a functionDefn without a table");
}

FunctionDef read_function(const Source& src, const pugi::xml_node& node) {
  FunctionDef f;
  f.name = trimmed(node.attribute("name").value());
  const std::string key = "function[" + f.name + "]";
  f.where = src.at(node, key);
  for (const pugi::xml_node& c : element_children(node)) {
    const std::string_view what = local_name(c);
    if (what == "independentVarRef") {
      f.independent.push_back(read_independent(src, c, key + ".independentVarRef"));
    } else if (what == "dependentVarRef") {
      f.dependent_var_id = required_attribute(src, c, key + ".dependentVarRef", "varID");
    } else if (what == "functionDefn") {
      read_function_table(src, c, key + ".functionDefn", f);
    } else if (what == "independentVarPts") {
      f.independent.push_back(read_independent(src, c, key + ".independentVarPts"));
      f.independent_points = parse_numbers(src, c, key + ".independentVarPts");
    } else if (what == "dependentVarPts") {
      f.dependent_var_id = required_attribute(src, c, key + ".dependentVarPts", "varID");
      f.dependent_points = parse_numbers(src, c, key + ".dependentVarPts");
    } else if (what != "description" && what != "provenance" && what != "provenanceRef") {
      src.fail(c, key + "." + std::string(what), "unexpected element in a function");
    }
  }
  if (f.dependent_var_id.empty()) src.fail(node, key, "a function without a dependentVarRef");
  if (f.independent.empty()) src.fail(node, key, "a function without an independentVarRef");
  return f;
}

CheckSignal read_signal(const Source& src, const pugi::xml_node& node, const std::string& key) {
  CheckSignal s;
  s.where = src.at(node, key);
  for (const char* id : {"varID", "signalID", "signalName"}) {
    if (const pugi::xml_node n = child_named(node, id)) {
      s.var_id = trimmed(n.child_value());
      break;
    }
  }
  if (s.var_id.empty()) src.fail(node, key, "a signal without a varID or signalName");
  const pugi::xml_node value = child_named(node, "signalValue");
  if (!value) src.fail(node, key, "a signal without a signalValue");
  s.value = parse_number(src, value, key + ".signalValue", value.child_value());
  if (const pugi::xml_node tol = child_named(node, "tol")) {
    s.tolerance = parse_number(src, tol, key + ".tol", tol.child_value());
  }
  return s;
}

CheckShot read_shot(const Source& src, const pugi::xml_node& node) {
  CheckShot shot;
  shot.name = trimmed(node.attribute("name").value());
  const std::string key = "checkData.staticShot[" + shot.name + "]";
  shot.where = src.at(node, key);
  for (const pugi::xml_node& group : element_children(node)) {
    const std::string_view what = local_name(group);
    const bool inputs = what == "checkInputs";
    if (!inputs && what != "checkOutputs" && what != "internalValues") continue;
    for (const pugi::xml_node& s : element_children(group)) {
      const std::string signal_key = key + "." + std::string(what) + ".signal";
      (inputs ? shot.inputs : shot.outputs).push_back(read_signal(src, s, signal_key));
    }
  }
  return shot;
}

FileHeader read_header(const pugi::xml_node& node) {
  FileHeader h;
  h.name = trimmed(node.attribute("name").value());
  for (const pugi::xml_node& c : element_children(node)) {
    const std::string_view what = local_name(c);
    if (what == "author") {
      const std::string org = trimmed(c.attribute("org").value());
      h.authors.push_back(trimmed(c.attribute("name").value()) +
                          (org.empty() ? "" : " (" + org + ")"));
    } else if (what == "creationDate") {
      h.creation_date = trimmed(c.attribute("date").value());
    } else if (what == "fileVersion") {
      h.file_version = collapsed(c.child_value());
    } else if (what == "description") {
      h.description = collapsed(c.child_value());
    } else if (what == "modificationRecord") {
      h.modifications.push_back(trimmed(c.attribute("modID").value()) + " " +
                                trimmed(c.attribute("date").value()) + ": " +
                                collapsed(child_named(c, "description").child_value()));
    } else if (what == "reference") {
      h.references.push_back(trimmed(c.attribute("refID").value()) + ": " +
                             trimmed(c.attribute("title").value()));
    }
  }
  return h;
}

void read_element(const Source& src, const pugi::xml_node& c, Document& doc) {
  const std::string_view what = local_name(c);
  if (what == "fileHeader") {
    doc.header = read_header(c);
  } else if (what == "variableDef") {
    doc.variables.push_back(read_variable(src, c));
  } else if (what == "breakpointDef") {
    doc.breakpoints.push_back(read_breakpoint(src, c));
  } else if (what == "griddedTableDef") {
    doc.tables.push_back(read_gridded_table(src, c, ""));
    if (doc.tables.back().gt_id.empty())
      src.fail(c, "griddedTableDef", "missing the attribute 'gtID'");
  } else if (what == "function") {
    doc.functions.push_back(read_function(src, c));
  } else if (what == "checkData") {
    for (const pugi::xml_node& shot : element_children(c)) {
      if (local_name(shot) == "staticShot") doc.check_shots.push_back(read_shot(src, shot));
    }
  } else if (what == "ungriddedTableDef") {
    src.fail(c, "ungriddedTableDef",
             "ungridded tables are not supported (docs/dave-ml.md); grid the data");
  } else {
    src.fail(c, std::string(what), "unknown DAVEfunc element <" + std::string(what) + ">");
  }
}

}  // namespace

Document parse_document(std::string_view xml, const std::string& file_name) {
  const Source src(std::string(xml), file_name);
  pugi::xml_document xml_doc;
  const pugi::xml_parse_result result =
      xml_doc.load_buffer(src.text().data(), src.text().size(), pugi::parse_default);
  if (!result) {
    throw InputError(SourceLocation{file_name, src.line_of(result.offset), "xml"},
                     std::string("malformed XML: ") + result.description());
  }
  const pugi::xml_node root = xml_doc.document_element();
  if (local_name(root) != "DAVEfunc") {
    src.fail(root, std::string(local_name(root)), "the root element must be <DAVEfunc>");
  }
  Document doc;
  doc.file = file_name;
  for (const pugi::xml_node& c : element_children(root)) {
    read_element(src, c, doc);
  }
  return doc;
}

Document read_document(const std::filesystem::path& file, const SourceLocation& named_at) {
  const SourceLocation asked_from =
      named_at.file.empty() ? SourceLocation{file.string(), 0, ""} : named_at;
  return parse_document(read_input_file(file, asked_from), file.string());
}

}  // namespace simspace::daveml
