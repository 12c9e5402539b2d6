cmake_minimum_required(VERSION 3.25)
project(simspace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SIMSPACE_WERROR "Treat warnings as errors" ON)
option(SIMSPACE_BUILD_TESTS "Build the unit and validation tests" ON)
option(SIMSPACE_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The Python module needs pybind11 and an interpreter with numpy: Debian's /usr/bin/python3.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYTHON_EXECUTABLE "${Python3_EXECUTABLE}")  # pybind11's own search of the interpreter
find_package(pybind11 CONFIG QUIET)
set(python_default OFF)
if(pybind11_FOUND AND Python3_FOUND)
  set(python_default ON)
endif()
option(SIMSPACE_BUILD_PYTHON "Build the Python module (pybind11)" ${python_default})
option(SIMSPACE_BUILD_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
set(SIMSPACE_VALIDATION_DIR "${PROJECT_SOURCE_DIR}/../shared/validation"
    CACHE PATH "Reference data produced by others (NESC check-cases, US76 tables)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

include(cmake/simspace_layer.cmake)

# Layers, linked one way only (docs/architecture.md). Each layer's headers live
# under src/<layer>/simspace/<layer>/ and are visible only to the layers above it.
# DEPENDS lists exactly the layers whose headers a layer includes (tests/check_layers.cmake,
# run by ctest, fails on an include outside the list and on a link that no include uses).
simspace_add_layer(core)
simspace_link(core fmt::fmt)
# The version, written once above, as simspace/core/version.hpp (generated, installed with core).
set(SIMSPACE_GENERATED_DIR "${PROJECT_BINARY_DIR}/generated")
configure_file(cmake/version.hpp.in "${SIMSPACE_GENERATED_DIR}/core/simspace/core/version.hpp" @ONLY)
target_include_directories(simspace_core PUBLIC "$<BUILD_INTERFACE:${SIMSPACE_GENERATED_DIR}/core>")
install(FILES "${SIMSPACE_GENERATED_DIR}/core/simspace/core/version.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/simspace/core)
simspace_add_layer(math DEPENDS core)
simspace_link(math Eigen3::Eigen)
simspace_add_layer(ode DEPENDS core math)
simspace_add_layer(env DEPENDS core math)
find_package(pugixml REQUIRED CONFIG)
simspace_add_layer(daveml DEPENDS core math)
simspace_link(daveml pugixml::pugixml)
simspace_add_layer(vehicle DEPENDS core daveml math)
simspace_add_layer(analysis DEPENDS core math)
simspace_add_layer(montecarlo DEPENDS core math)
simspace_add_layer(flow DEPENDS core math vehicle)
simspace_add_layer(dynamics DEPENDS core env flow math vehicle)
simspace_add_layer(guidance DEPENDS core dynamics env flow math)
simspace_add_layer(sim DEPENDS analysis core dynamics env flow guidance math ode vehicle)
simspace_add_layer(safety DEPENDS core env math ode sim vehicle)
# Debian ships two NLoptConfig.cmake (C: cmake/nlopt, C++: cmake/nlopt_cxx); we need the C++ one.
find_package(NLopt REQUIRED CONFIG NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
simspace_add_layer(nlp DEPENDS core math)
simspace_link(nlp NLopt::nlopt_cxx)
simspace_add_layer(staging DEPENDS core math)
simspace_add_layer(hste DEPENDS core env math ode staging)
simspace_add_layer(trajopt DEPENDS core math nlp sim)
find_package(yaml-cpp REQUIRED)
simspace_add_layer(io DEPENDS core daveml env guidance hste math nlp ode safety sim staging trajopt vehicle)
find_package(nlohmann_json REQUIRED)
simspace_link(io yaml-cpp nlohmann_json::nlohmann_json)
# The optimisation hierarchy as one job (docs/design.md).
simspace_add_layer(design DEPENDS core hste io sim staging trajopt)
# Monte Carlo campaigns (docs/montecarlo.md): threads always, MPI ranks when MPI is found.
simspace_add_layer(campaign DEPENDS core io montecarlo safety sim trajopt)
option(SIMSPACE_MPI "Run Monte Carlo campaigns across MPI ranks when MPI is found" ON)
if(SIMSPACE_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  simspace_link(campaign MPI::MPI_CXX)
  target_compile_definitions(simspace_campaign PRIVATE SIMSPACE_HAVE_MPI=1)
  set(SIMSPACE_MPIEXEC "${MPIEXEC_EXECUTABLE}")
endif()
find_package(Threads REQUIRED)
simspace_link(campaign Threads::Threads)
# report.html from a run's output folder, its front-end libraries inlined at build time.
simspace_add_layer(report DEPENDS core)
simspace_link(report nlohmann_json::nlohmann_json)
include(cmake/simspace_report_assets.cmake)

simspace_write_layers("${PROJECT_BINARY_DIR}/simspace_layers.cmake")
include(cmake/simspace_package.cmake)

add_subdirectory(apps/simspace)
if(SIMSPACE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tools)

if(SIMSPACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SIMSPACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SIMSPACE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
