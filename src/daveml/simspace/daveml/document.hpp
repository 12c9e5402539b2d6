#pragma once
/// A DAVE-ML file (AIAA S-119, DAVE-ML 2.0) as read, before compilation: the elements simspace
/// supports (docs/dave-ml.md), each remembering the file line it was written on so that a
/// later check (an unknown reference, a cycle, a table of the wrong size) can point at it.
/// Plain data; daveml::read_document fills it, daveml::Model compiles it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"

namespace simspace::daveml {

/// One MathML content element of a `calculation`: an operator application, a variable
/// reference, a number or a piecewise choice.
struct Expression {
  /// What the node is.
  enum class Kind {
    apply,      ///< `apply`: `op` applied to `args`
    variable,   ///< `ci`: the value of variable `name`
    number,     ///< `cn`, `pi`, `exponentiale`, `true`, `false`: `value`
    piecewise,  ///< `piecewise`: args are (value, condition) pairs, then the `otherwise` value
  };
  Kind kind = Kind::number;
  std::string op;                ///< apply: the operator element's name ("plus", "arctan", ...)
  std::string name;              ///< variable: the varID referred to
  double value = 0.0;            ///< number: the value
  bool has_otherwise = false;    ///< piecewise: whether the last argument is `otherwise`
  std::vector<Expression> args;  ///< operands (apply) or pieces (piecewise)
  SourceLocation where;          ///< file, line and element path
};

/// A `variableDef`: a named signal, a constant (initialValue), a calculated value or an input.
struct VariableDef {
  std::string var_id;                     ///< the varID other elements refer to
  std::string name;                       ///< the name attribute (often an AIAA standard name)
  std::string units;                      ///< the units attribute, as written
  std::optional<double> initial_value;    ///< initialValue, in `units`
  std::optional<Expression> calculation;  ///< the MathML of `calculation`, if any
  bool is_input = false;                  ///< carries `isInput`
  bool is_output = false;                 ///< carries `isOutput`
  SourceLocation where;                   ///< the variableDef element
};

/// A `breakpointDef`: the breakpoints of one table axis.
struct BreakpointDef {
  std::string bp_id;           ///< bpID
  std::string units;           ///< units attribute
  std::vector<double> values;  ///< bpVals, strictly increasing
  SourceLocation where;        ///< the breakpointDef element
};

/// A `griddedTableDef`: values over the product of its breakpoint sets, the last axis fastest.
struct GriddedTableDef {
  std::string gt_id;                ///< gtID ("" for a table written inside a function)
  std::vector<std::string> bp_ids;  ///< bpRef's, slowest axis first
  std::vector<double> data;         ///< dataTable, row-major
  SourceLocation where;             ///< the griddedTableDef element
};

/// An `independentVarRef` of a function: which variable is an axis and how it is limited.
struct IndependentVarRef {
  std::string var_id;                    ///< the axis variable
  std::optional<double> min;             ///< min attribute (axis units)
  std::optional<double> max;             ///< max attribute
  bool extrapolate_below = false;        ///< extrapolate = "min" or "both"
  bool extrapolate_above = false;        ///< extrapolate = "max" or "both"
  std::string interpolation = "linear";  ///< interpolationType
  SourceLocation where;                  ///< the independentVarRef element
};

/// A `function`: a dependent variable tabulated over independent ones.
struct FunctionDef {
  std::string name;                            ///< name attribute
  std::vector<IndependentVarRef> independent;  ///< one per table axis, in axis order
  std::string dependent_var_id;                ///< dependentVarRef
  /// The table: a griddedTableRef's gtID, or "" with `inline_table` set.
  std::string table_ref;
  std::optional<GriddedTableDef> inline_table;  ///< a griddedTableDef inside functionDefn
  /// DAVE-ML 1.x simple form: independentVarPts / dependentVarPts (one axis).
  std::vector<double> independent_points;
  std::vector<double> dependent_points;
  SourceLocation where;  ///< the function element
};

/// The `fileHeader`: where the model comes from.
struct FileHeader {
  std::string name;                        ///< name attribute
  std::vector<std::string> authors;        ///< "name (org)" of each author
  std::string creation_date;               ///< creationDate date attribute
  std::string file_version;                ///< fileVersion text
  std::string description;                 ///< description text, whitespace collapsed
  std::vector<std::string> modifications;  ///< "modID date: description" per record
  std::vector<std::string> references;     ///< "refID: title" per reference
};

/// One signal of a check case: a variable and its value (and, for outputs, the tolerance).
struct CheckSignal {
  std::string var_id;               ///< varID (or signalName resolved to a varID)
  double value = 0.0;               ///< signalValue, in the variable's units
  std::optional<double> tolerance;  ///< tol: the allowed absolute difference
  SourceLocation where;             ///< the signal element
};

/// A `staticShot` of `checkData`: inputs and the outputs the model must give for them.
struct CheckShot {
  std::string name;                  ///< name attribute
  std::vector<CheckSignal> inputs;   ///< checkInputs
  std::vector<CheckSignal> outputs;  ///< checkOutputs (and internalValues)
  SourceLocation where;              ///< the staticShot element
};

/// A whole DAVEfunc file.
struct Document {
  std::string file;  ///< the path it was read from
  FileHeader header;
  std::vector<VariableDef> variables;
  std::vector<BreakpointDef> breakpoints;
  std::vector<GriddedTableDef> tables;
  std::vector<FunctionDef> functions;
  std::vector<CheckShot> check_shots;
};

}  // namespace simspace::daveml
