find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (tolerances, validation data lookup).
add_library(simspace_testing INTERFACE)
target_include_directories(simspace_testing INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(simspace_testing INTERFACE
  SIMSPACE_VALIDATION_DIR="${SIMSPACE_VALIDATION_DIR}"
  SIMSPACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SIMSPACE_CLI_PATH="$<TARGET_FILE:simspace>")
target_link_libraries(simspace_testing INTERFACE GTest::gtest GTest::gtest_main)

# simspace_add_test_dir(<name> <dir> <libs...>): one executable per folder of tests.
function(simspace_add_test_dir name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${dir}/*.cpp")
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE simspace_testing ${ARGN})
  simspace_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name}
                       WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
endfunction()

# Unit tests mirror the layers: tests/unit/<layer>/ tests src/<layer>/.
foreach(layer IN LISTS SIMSPACE_LAYERS)
  simspace_add_test_dir(unit_${layer} "${CMAKE_CURRENT_SOURCE_DIR}/unit/${layer}" simspace_${layer})
endforeach()

# Comparisons against references produced by others, and end-to-end tests of the program.
simspace_add_test_dir(validation "${CMAKE_CURRENT_SOURCE_DIR}/validation" ${SIMSPACE_LAYER_TARGETS})
if(TARGET validation)
  add_dependencies(validation simspace)
endif()

# Monte Carlo across MPI ranks (when MPI was found): the same bytes on 1 process, 2 and 4 ranks.
# Not under the sanitizers: OpenMPI's own allocations at exit are reported as leaks.
if(TARGET simspace AND SIMSPACE_MPIEXEC AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME MonteCarlo.MpiRanksGiveTheSameSamplesAndStatistics
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/validation/montecarlo_mpi.sh
                   $<TARGET_FILE:simspace> ${SIMSPACE_MPIEXEC}
                   ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/montecarlo/fast_campaign.yaml)
  set_tests_properties(MonteCarlo.MpiRanksGiveTheSameSamplesAndStatistics PROPERTIES
                       TIMEOUT 120 LABELS mpi)
endif()

# The layer order: includes follow DEPENDS and every link is used (on the sources), and the
# check itself rejects a tree that breaks both rules (a fixture).
add_test(NAME Layers.IncludesFollowTheLayerOrderAndLinksEqualIncludes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}/src
                 -DLAYERS_FILE=${PROJECT_BINARY_DIR}/simspace_layers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME Layers.TheCheckRejectsAnIncludeOfALayerAbove
         COMMAND ${CMAKE_COMMAND} -DSOURCE_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/layers/src
                 -DLAYERS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/layers/layers.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(Layers.TheCheckRejectsAnIncludeOfALayerAbove PROPERTIES
                     PASS_REGULAR_EXPRESSION "includes simspace/sim/, but layer 'core'.*links 'core'")

# The bad-input corpus: each case of tests/corpus/cases runs the program on an edited copy of
# tests/corpus/base and checks its exit status and what its error names (tests/corpus/README.md).
if(TARGET simspace)
  add_test(NAME InputCorpus.EveryCaseExitsAsDocumentedAndNamesItsKey
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.sh $<TARGET_FILE:simspace>)
  set_tests_properties(InputCorpus.EveryCaseExitsAsDocumentedAndNamesItsKey PROPERTIES TIMEOUT 900)
endif()

# The installed package: `cmake --install` into a fresh prefix, a project outside the tree
# (tests/consumer/) built against it alone, flying the SLV-3 mission to orbit.
add_test(NAME Package.AConsumerBuildsAgainstTheInstallAndFliesSlv3ToOrbit
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_test
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DMISSION=${PROJECT_SOURCE_DIR}/examples/slv3/mission.yaml
                 -DCOMPILER=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.cmake)
set_tests_properties(Package.AConsumerBuildsAgainstTheInstallAndFliesSlv3ToOrbit PROPERTIES
                     TIMEOUT 900 PASS_REGULAR_EXPRESSION "flight: ok")

# The Python module's pytest files (tests/python/), one CTest test each, importing the module
# from the build tree; the program's outputs are what they compare with.
if(SIMSPACE_BUILD_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
  foreach(test_file IN LISTS python_tests)
    get_filename_component(stem "${test_file}" NAME_WE)
    add_test(NAME Python.${stem}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider "${test_file}"
             WORKING_DIRECTORY "${PROJECT_BINARY_DIR}")
    set_tests_properties(Python.${stem} PROPERTIES TIMEOUT 600 LABELS python ENVIRONMENT
      "PYTHONPATH=${SIMSPACE_PYTHON_DIR};SIMSPACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SIMSPACE_CLI=$<TARGET_FILE:simspace>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# The report in a real browser (Debian's chromium, headless, driven by playwright-core from
# report/package-lock.json): no console error, every plot drawn, the map's paths present, and a
# screenshot of the SLV-3 report saved as build/<preset>/report_test/report_slv3.png. Release
# builds only (the sanitised and debug builds fly too slowly for a browser's patience).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND TARGET simspace)
  add_test(NAME Report.TheSlv3ReportOpensInChromiumWithEveryPlotAndTheMapDrawn
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:simspace>
                   ${PROJECT_SOURCE_DIR}/examples/slv3/mission.yaml
                   ${PROJECT_BINARY_DIR}/report_test
                   ${SIMSPACE_NPM_DIR}/node_modules/playwright-core)
  set_tests_properties(Report.TheSlv3ReportOpensInChromiumWithEveryPlotAndTheMapDrawn PROPERTIES
                       TIMEOUT 300 LABELS browser)
  # The report of the SLV-3 example campaign (100 samples): every histogram and scatter drawn,
  # the impact ellipses on the maps; the screenshot report_test/report_montecarlo.png.
  add_test(NAME Report.TheCampaignReportOpensInChromiumWithEveryHistogramScatterAndEllipseDrawn
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:simspace>
                   ${PROJECT_SOURCE_DIR}/examples/montecarlo/slv3_campaign.yaml
                   ${PROJECT_BINARY_DIR}/report_test
                   ${SIMSPACE_NPM_DIR}/node_modules/playwright-core montecarlo)
  set_tests_properties(
    Report.TheCampaignReportOpensInChromiumWithEveryHistogramScatterAndEllipseDrawn PROPERTIES
    TIMEOUT 300 LABELS browser)
endif()
