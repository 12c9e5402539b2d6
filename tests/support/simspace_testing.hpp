#pragma once
/// Helpers shared by the test programs: where the reference data is, and a
/// skip that says why when it is absent.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace simspace::testing {

/// Folder of reference data produced by others (CMake cache SIMSPACE_VALIDATION_DIR).
inline std::filesystem::path validation_dir() {
  return SIMSPACE_VALIDATION_DIR;
}

/// Root of the source tree, for examples and mission files.
inline std::filesystem::path source_dir() {
  return SIMSPACE_SOURCE_DIR;
}

/// "Suite.Test" of the running test, fit for a file name ('/' of parameterised tests as '_').
inline std::string test_scratch_name() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info == nullptr ? std::string("no_test")
                                     : std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  return name;
}

/// The running test's own folder under the temporary folder, `prefix`/Suite.Test (created).
/// CTest runs each test as its own process, several at once: a folder shared by two tests
/// lets one overwrite the other's files between its write and its read.
inline std::filesystem::path test_scratch_dir(const std::string& prefix) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / prefix / test_scratch_name();
  std::filesystem::create_directories(dir);
  return dir;
}

/// Path of the built `simspace` program.
inline std::filesystem::path cli_path() {
  return SIMSPACE_CLI_PATH;
}

}  // namespace simspace::testing

/// Skips the current test, naming the missing reference file.
#define SIMSPACE_REQUIRE_VALIDATION_FILE(path)                                                \
  do {                                                                                        \
    if (!std::filesystem::exists(path)) {                                                     \
      GTEST_SKIP() << "reference data not found: " << (path)                                  \
                   << " (set -DSIMSPACE_VALIDATION_DIR=... to the shared/validation folder)"; \
    }                                                                                         \
  } while (0)
