#pragma once
/// Helpers shared by the nlp unit tests.

#include <initializer_list>

#include "simspace/math/types.hpp"

namespace simspace::nlp::testing {

/// A vector of the listed values.
inline VecX v(std::initializer_list<double> values) {
  VecX out(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double d : values) out[i++] = d;
  return out;
}

}  // namespace simspace::nlp::testing
