#include "simspace/daveml/program.hpp"

#include <algorithm>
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

double truth(bool b) { return b ? 1.0 : 0.0; }

}  // namespace

void Program::run(std::span<double> s) const {
  for (const Instruction& in : code_) {
    const double a = s[in.arg[0]];
    const double b = s[in.arg[1]];
    const double c = s[in.arg[2]];
    double r = 0.0;
    switch (in.code) {
      case OpCode::copy: r = a; break;
      case OpCode::add: r = a + b; break;
      case OpCode::sub: r = a - b; break;
      case OpCode::neg: r = -a; break;
      case OpCode::mul: r = a * b; break;
      case OpCode::div: r = a / b; break;
      case OpCode::pow: r = std::pow(a, b); break;
      case OpCode::abs: r = std::abs(a); break;
      case OpCode::sqrt: r = std::sqrt(a); break;
      case OpCode::sin: r = std::sin(a); break;
      case OpCode::cos: r = std::cos(a); break;
      case OpCode::tan: r = std::tan(a); break;
      case OpCode::asin: r = std::asin(a); break;
      case OpCode::acos: r = std::acos(a); break;
      case OpCode::atan: r = std::atan(a); break;
      case OpCode::atan2: r = std::atan2(a, b); break;
      case OpCode::exp: r = std::exp(a); break;
      case OpCode::ln: r = std::log(a); break;
      case OpCode::log10: r = std::log10(a); break;
      case OpCode::floor: r = std::floor(a); break;
      case OpCode::ceil: r = std::ceil(a); break;
      case OpCode::quotient: r = std::trunc(a / b); break;
      case OpCode::rem: r = std::fmod(a, b); break;
      case OpCode::min: r = std::min(a, b); break;
      case OpCode::max: r = std::max(a, b); break;
      case OpCode::lt: r = truth(a < b); break;
      case OpCode::gt: r = truth(a > b); break;
      case OpCode::le: r = truth(a <= b); break;
      case OpCode::ge: r = truth(a >= b); break;
      case OpCode::eq: r = truth(a == b); break;
      case OpCode::ne: r = truth(a != b); break;
      case OpCode::and_: r = truth(a != 0.0 && b != 0.0); break;
      case OpCode::or_: r = truth(a != 0.0 || b != 0.0); break;
      case OpCode::not_: r = truth(a == 0.0); break;
      case OpCode::select: r = a != 0.0 ? b : c; break;
      case OpCode::clamp: r = std::min(std::max(a, b), c); break;
      case OpCode::table1: r = tables1_[in.table](a); break;
      case OpCode::table2: r = tables2_[in.table](a, b); break;
      case OpCode::table3: r = tables3_[in.table](a, b, c); break;
    }
    s[in.dst] = r;
  }
}

}  // namespace simspace::daveml
