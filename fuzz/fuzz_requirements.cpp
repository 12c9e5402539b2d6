/// libFuzzer target: a requirements file through `simspace check` (design::read_requirements,
/// docs/design.md). Bad input must end in an InputError; any other exception, a crash, a hang
/// or a run-away allocation is a defect (docs/fuzzing.md).

#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "simspace/core/error.hpp"
#include "simspace/design/requirements.hpp"
#include "simspace/io/config_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const simspace::fuzz::FuzzInput input = simspace::fuzz::split_input(data, size);
  try {
    (void)simspace::design::read_requirements(simspace::io::parse_config(input.yaml, input.file),
                                              input.file);
  } catch (const simspace::InputError&) {
    // the expected answer to bad input
  }
  return 0;
}
