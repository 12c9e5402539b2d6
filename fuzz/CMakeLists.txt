# libFuzzer targets (docs/fuzzing.md): configured by the `fuzz` preset (clang, ASan + UBSan).
foreach(target fuzz_mission fuzz_run fuzz_requirements)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE simspace_io simspace_design)
  target_compile_definitions(${target} PRIVATE SIMSPACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
