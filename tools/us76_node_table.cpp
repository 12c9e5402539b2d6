/// Writes src/env/simspace/env/us76_node_states.inc: the US76 upper-atmosphere node states of
/// the default grid, integrated (env::Us76Atmosphere::integrate_node_states). Run after a change
/// to the number-density equations or the grid:
///   cmake --build build/release --target us76_node_table &&
///   build/release/tools/us76_node_table > src/env/simspace/env/us76_node_states.inc
/// tests/unit/env/us76_node_table_test.cpp fails while the file and the integration differ.

#include <iostream>

#include "simspace/env/us76_atmosphere.hpp"

int main() {
  using simspace::env::Us76Atmosphere;
  std::cout << Us76Atmosphere::node_states_source(Us76Atmosphere::integrate_node_states(1.0));
  return 0;
}
