#include "simspace/safety/debris.hpp"

namespace simspace::safety {

double DebrisConfig::drag_coefficient_at(double mach) const {
  if (drag_table) return (*drag_table)(mach);
  return drag_coefficient.value_or(k_tumbling_drag_coefficient);
}

}  // namespace simspace::safety
