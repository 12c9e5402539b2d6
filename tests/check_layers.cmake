# Checks that the layers' includes and their CMake links agree (docs/architecture.md):
#  - a file of layer L includes "simspace/M/..." only for M = L or M among L's DEPENDS (so no
#    file includes a header of a layer above it, nor of one it does not declare);
#  - every layer L DEPENDS on is included by some file of L (links equal includes).
# Run by ctest:
#   cmake -DSOURCE_ROOT=<dir holding one folder per layer> -DLAYERS_FILE=<file> -P check_layers.cmake
# LAYERS_FILE sets SIMSPACE_LAYERS (the layers in build order) and SIMSPACE_DEPS_<layer> (each
# layer's DEPENDS), as the build writes it to <build>/simspace_layers.cmake.
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED SOURCE_ROOT OR NOT DEFINED LAYERS_FILE)
  message(FATAL_ERROR "usage: cmake -DSOURCE_ROOT=... -DLAYERS_FILE=... -P check_layers.cmake")
endif()
include("${LAYERS_FILE}")
get_filename_component(SOURCE_ROOT "${SOURCE_ROOT}" ABSOLUTE)

set(include_regex "^[ \t]*#[ \t]*include[ \t]*\"simspace/([a-z_0-9]+)/")
set(problems "")
set(file_count 0)
foreach(layer IN LISTS SIMSPACE_LAYERS)
  set(allowed ${SIMSPACE_DEPS_${layer}})
  set(used "")
  file(GLOB_RECURSE files "${SOURCE_ROOT}/${layer}/*.hpp" "${SOURCE_ROOT}/${layer}/*.cpp")
  foreach(file IN LISTS files)
    math(EXPR file_count "${file_count} + 1")
    file(STRINGS "${file}" lines REGEX "${include_regex}")
    foreach(line IN LISTS lines)
      string(REGEX MATCH "${include_regex}" _ "${line}")
      set(other "${CMAKE_MATCH_1}")
      if(other STREQUAL layer)
        continue()
      endif()
      list(APPEND used "${other}")
      if(NOT other IN_LIST allowed)
        file(RELATIVE_PATH rel "${SOURCE_ROOT}" "${file}")
        string(JOIN ", " allowed_text ${allowed})
        list(APPEND problems
             "${rel}: includes simspace/${other}/, but layer '${layer}' depends only on [${allowed_text}]")
      endif()
    endforeach()
  endforeach()
  foreach(dep IN LISTS allowed)
    if(NOT dep IN_LIST used)
      list(APPEND problems
           "layer '${layer}' links '${dep}' (DEPENDS) but none of its files includes simspace/${dep}/")
    endif()
  endforeach()
endforeach()

list(LENGTH problems count)
if(count GREATER 0)
  string(JOIN "\n  " text ${problems})
  message(FATAL_ERROR "${count} layer problem(s):\n  ${text}")
endif()
list(LENGTH SIMSPACE_LAYERS layer_count)
message(STATUS "${layer_count} layers, ${file_count} files: every include follows the layer order and every link is used")
