#pragma once
/// A compiled DAVE-ML model: a flat list of instructions over one vector of doubles (the
/// slots), in dependency order, with simspace's own tables for the functions. No XML, no
/// strings and no lookups by name at evaluation time: a flight sets the input slots, runs the
/// list once and reads the output slots. Immutable after compilation; `run` is const and
/// allocation-free, so one program serves many threads, each with its own slots.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "simspace/math/interp/table.hpp"

namespace simspace::daveml {

/// What an instruction computes; a, b, c are its operand slots, `dst` its result slot.
enum class OpCode : std::uint8_t {
  copy,      ///< a
  add,       ///< a + b
  sub,       ///< a - b
  neg,       ///< -a
  mul,       ///< a * b
  div,       ///< a / b
  pow,       ///< a^b
  abs,       ///< |a|
  sqrt,      ///< sqrt(a)
  sin,       ///< sin(a), a in rad
  cos,       ///< cos(a)
  tan,       ///< tan(a)
  asin,      ///< asin(a)
  acos,      ///< acos(a)
  atan,      ///< atan(a)
  atan2,     ///< atan2(a, b): MathML arctan with two arguments
  exp,       ///< e^a
  ln,        ///< natural logarithm
  log10,     ///< base-10 logarithm
  floor,     ///< floor(a)
  ceil,      ///< ceiling(a)
  quotient,  ///< trunc(a / b), MathML's integer quotient
  rem,       ///< fmod(a, b)
  min,       ///< min(a, b)
  max,       ///< max(a, b)
  lt,        ///< a < b ? 1 : 0
  gt,        ///< a > b
  le,        ///< a <= b
  ge,        ///< a >= b
  eq,        ///< a == b
  ne,        ///< a != b
  and_,      ///< a != 0 && b != 0
  or_,       ///< a != 0 || b != 0
  not_,      ///< a == 0
  select,    ///< a != 0 ? b : c (a piecewise piece)
  clamp,     ///< min(max(a, b), c): a function's input limited to its range
  table1,    ///< tables1[table](a)
  table2,    ///< tables2[table](a, b)
  table3,    ///< tables3[table](a, b, c)
};

/// One step of a program.
struct Instruction {
  OpCode code = OpCode::copy;
  std::uint32_t dst = 0;               ///< result slot
  std::array<std::uint32_t, 3> arg{};  ///< operand slots (unused ones 0)
  std::uint32_t table = 0;             ///< index of the table of a table1/2/3 instruction
};

/// See the file comment. Built by daveml::Model; read by the flight models and tests.
class Program {
 public:
  /// A new slot with `initial` as the value `reset` gives it; returns its index.
  std::uint32_t add_slot(double initial);
  /// Appends an instruction (operands must be existing slots; InputError otherwise).
  void add(const Instruction& instruction);
  /// Adds a table and returns its index for a table1/2/3 instruction.
  std::uint32_t add_table(interp::Table1D table);
  std::uint32_t add_table(interp::Table2D table);  ///< as above, 2-D
  std::uint32_t add_table(interp::Table3D table);  ///< as above, 3-D

  std::size_t slot_count() const noexcept { return initial_.size(); }  ///< slots needed
  /// The instructions, in evaluation order.
  std::span<const Instruction> instructions() const noexcept { return code_; }

  /// Writes the initial value of every slot (constants, initialValues, NaN for inputs).
  /// `slots` must have slot_count() elements.
  void reset(std::span<double> slots) const;
  /// Runs every instruction once on `slots` (inputs already set). Throws interp::OutOfRange
  /// only for a NaN table coordinate (the compiled tables clamp or extrapolate linearly).
  void run(std::span<double> slots) const;

 private:
  std::vector<double> initial_;
  std::vector<Instruction> code_;
  std::vector<interp::Table1D> tables1_;
  std::vector<interp::Table2D> tables2_;
  std::vector<interp::Table3D> tables3_;
};

}  // namespace simspace::daveml
