/// libFuzzer target: a mission file through everything `simspace check` does (load with
/// includes, build every model, walk the phase sequence, order every phase's blocks). Bad input
/// must end in an InputError; any other exception, a crash, a hang or a run-away allocation is
/// a defect (docs/fuzzing.md).

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const simspace::fuzz::FuzzInput input = simspace::fuzz::split_input(data, size);
  try {
    const auto mission = simspace::io::build_mission(
        simspace::io::parse_config(input.yaml, input.file));
    const simspace::sim::FlightModel model(mission);
    (void)simspace::sim::describe_plan(model);
  } catch (const simspace::InputError&) {
    // the expected answer to bad input
  }
  return 0;
}
