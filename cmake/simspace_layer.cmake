include(GNUInstallDirs)

# simspace_add_layer(<name> [DEPENDS <layer>...])
#
# One static library per layer, named simspace_<name>, built from every .cpp in
# src/<name>/simspace/<name>/. Its include root is src/<name>, so a header is
# reached as "simspace/<name>/file.hpp" by this layer and by the layers that
# depend on it, and by nothing else: an include against the arrow fails to build.
# `cmake --install` installs the library and its headers, exported as simspace::<name>.
function(simspace_add_layer name)
  cmake_parse_arguments(L "" "" "DEPENDS" ${ARGN})
  set(dir "${PROJECT_SOURCE_DIR}/src/${name}")
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS "${dir}/simspace/${name}/*.cpp")
  file(GLOB_RECURSE hdrs CONFIGURE_DEPENDS "${dir}/simspace/${name}/*.hpp")
  if(srcs)
    add_library(simspace_${name} STATIC ${srcs} ${hdrs})
    set(scope PUBLIC)
    simspace_warnings(simspace_${name})
    set_target_properties(simspace_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()  # a header-only layer
    add_library(simspace_${name} INTERFACE ${hdrs})
    set(scope INTERFACE)
  endif()
  add_library(simspace::${name} ALIAS simspace_${name})
  target_include_directories(simspace_${name} ${scope} "$<BUILD_INTERFACE:${dir}>"
                             "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  # Installed as simspace::<name> (simspaceConfig.cmake), its headers under include/simspace/.
  set_target_properties(simspace_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS simspace_${name} EXPORT simspaceTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY "${dir}/simspace" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
  target_compile_features(simspace_${name} ${scope} cxx_std_20)
  foreach(dep IN LISTS L_DEPENDS)
    target_link_libraries(simspace_${name} ${scope} simspace_${dep})
  endforeach()
  set_property(GLOBAL PROPERTY SIMSPACE_DEPS_${name} "${L_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY SIMSPACE_LAYERS ${name})
  get_property(layers GLOBAL PROPERTY SIMSPACE_LAYERS)
  set(SIMSPACE_LAYERS ${layers} PARENT_SCOPE)
  list(TRANSFORM layers PREPEND simspace_ OUTPUT_VARIABLE targets)
  set(SIMSPACE_LAYER_TARGETS ${targets} PARENT_SCOPE)
endfunction()

function(simspace_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wnon-virtual-dtor -Wconversion-null)
  if(SIMSPACE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# simspace_link(<layer> <libs...>): public link dependencies of a layer, header-only or not.
function(simspace_link name)
  get_target_property(type simspace_${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_link_libraries(simspace_${name} INTERFACE ${ARGN})
  else()
    target_link_libraries(simspace_${name} PUBLIC ${ARGN})
  endif()
endfunction()

# simspace_write_layers(<file>): the layers in order and each one's DEPENDS, as set() lines
# for tests/check_layers.cmake (which checks that includes follow them and links are used).
function(simspace_write_layers file)
  get_property(layers GLOBAL PROPERTY SIMSPACE_LAYERS)
  set(text "# Written by CMake (cmake/simspace_layer.cmake): the layers and their DEPENDS.\n")
  string(APPEND text "set(SIMSPACE_LAYERS ${layers})\n")
  foreach(layer IN LISTS layers)
    get_property(deps GLOBAL PROPERTY SIMSPACE_DEPS_${layer})
    string(APPEND text "set(SIMSPACE_DEPS_${layer} \"${deps}\")\n")
  endforeach()
  file(WRITE "${file}" "${text}")
endfunction()
