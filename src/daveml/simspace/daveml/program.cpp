#include "simspace/daveml/program.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::daveml {

std::uint32_t Program::add_slot(double initial) {
  initial_.push_back(initial);
  return static_cast<std::uint32_t>(initial_.size() - 1);
}

void Program::add(const Instruction& instruction) {
  const auto valid = [&](std::uint32_t s) { return s < initial_.size(); };
  if (!valid(instruction.dst) ||
      !std::all_of(instruction.arg.begin(), instruction.arg.end(), valid)) {
    throw InputError("daveml.program", "an instruction refers to a slot that does not exist");
  }
  code_.push_back(instruction);
}

std::uint32_t Program::add_table(interp::Table1D table) {
  tables1_.push_back(std::move(table));
  return static_cast<std::uint32_t>(tables1_.size() - 1);
}

std::uint32_t Program::add_table(interp::Table2D table) {
  tables2_.push_back(std::move(table));
  return static_cast<std::uint32_t>(tables2_.size() - 1);
}

std::uint32_t Program::add_table(interp::Table3D table) {
  tables3_.push_back(std::move(table));
  return static_cast<std::uint32_t>(tables3_.size() - 1);
}

void Program::reset(std::span<double> slots) const {
  std::copy(initial_.begin(), initial_.end(), slots.begin());
}

namespace {

double truth(bool b) {
  return b ? 1.0 : 0.0;
}

using Arithmetic = double (*)(double, double, double);

/// The instructions that are not table lookups, indexed by OpCode (in its order).
constexpr std::array<Arithmetic, 36> k_arithmetic{
    [](double a, double, double) { return a; },
    [](double a, double b, double) { return a + b; },
    [](double a, double b, double) { return a - b; },
    [](double a, double, double) { return -a; },
    [](double a, double b, double) { return a * b; },
    [](double a, double b, double) { return a / b; },
    [](double a, double b, double) { return std::pow(a, b); },
    [](double a, double, double) { return std::abs(a); },
    [](double a, double, double) { return std::sqrt(a); },
    [](double a, double, double) { return std::sin(a); },
    [](double a, double, double) { return std::cos(a); },
    [](double a, double, double) { return std::tan(a); },
    [](double a, double, double) { return std::asin(a); },
    [](double a, double, double) { return std::acos(a); },
    [](double a, double, double) { return std::atan(a); },
    [](double a, double b, double) { return std::atan2(a, b); },
    [](double a, double, double) { return std::exp(a); },
    [](double a, double, double) { return std::log(a); },
    [](double a, double, double) { return std::log10(a); },
    [](double a, double, double) { return std::floor(a); },
    [](double a, double, double) { return std::ceil(a); },
    [](double a, double b, double) { return std::trunc(a / b); },
    [](double a, double b, double) { return std::fmod(a, b); },
    [](double a, double b, double) { return std::min(a, b); },
    [](double a, double b, double) { return std::max(a, b); },
    [](double a, double b, double) { return truth(a < b); },
    [](double a, double b, double) { return truth(a > b); },
    [](double a, double b, double) { return truth(a <= b); },
    [](double a, double b, double) { return truth(a >= b); },
    [](double a, double b, double) { return truth(a == b); },
    [](double a, double b, double) { return truth(a != b); },
    [](double a, double b, double) { return truth(a != 0.0 && b != 0.0); },
    [](double a, double b, double) { return truth(a != 0.0 || b != 0.0); },
    [](double a, double, double) { return truth(a == 0.0); },
    [](double a, double b, double c) { return a != 0.0 ? b : c; },
    [](double a, double b, double c) { return std::min(std::max(a, b), c); },
};
static_assert(k_arithmetic.size() == static_cast<std::size_t>(OpCode::table1),
              "one entry per OpCode before the table lookups");

}  // namespace

void Program::run(std::span<double> s) const {
  for (const Instruction& in : code_) {
    const double a = s[in.arg[0]];
    const double b = s[in.arg[1]];
    const double c = s[in.arg[2]];
    switch (in.code) {
      case OpCode::table1:
        s[in.dst] = tables1_[in.table](a);
        break;
      case OpCode::table2:
        s[in.dst] = tables2_[in.table](a, b);
        break;
      case OpCode::table3:
        s[in.dst] = tables3_[in.table](a, b, c);
        break;
      // The commonest operations inline (a third faster on the NESC brick), the rest by table.
      case OpCode::add:
        s[in.dst] = a + b;
        break;
      case OpCode::sub:
        s[in.dst] = a - b;
        break;
      case OpCode::mul:
        s[in.dst] = a * b;
        break;
      case OpCode::div:
        s[in.dst] = a / b;
        break;
      default:
        s[in.dst] = k_arithmetic[static_cast<std::size_t>(in.code)](a, b, c);
    }
  }
}

}  // namespace simspace::daveml
