# The Python module `simspace` (docs/python.md): the extension _simspace (pybind11) over the
# io and campaign layers, and the package python/simspace/ around it, assembled in <build>/python/simspace/
# so that PYTHONPATH=<build>/python imports it.
file(GLOB python_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(_simspace MODULE ${python_srcs})
target_link_libraries(_simspace PRIVATE simspace_io simspace_campaign simspace_design)
simspace_warnings(_simspace)
set(SIMSPACE_PYTHON_DIR "${PROJECT_BINARY_DIR}/python" PARENT_SCOPE)
set_target_properties(_simspace PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                           "${PROJECT_BINARY_DIR}/python/simspace")
set(init_py "${PROJECT_BINARY_DIR}/python/simspace/__init__.py")
add_custom_command(OUTPUT "${init_py}"
                   COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/simspace/__init__.py"
                           "${init_py}"
                   DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/simspace/__init__.py")
add_custom_target(simspace_python_package ALL DEPENDS "${init_py}")
add_dependencies(_simspace simspace_python_package)
