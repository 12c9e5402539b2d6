# Generators of source files; built only on request (not part of `all`).
add_executable(us76_node_table EXCLUDE_FROM_ALL us76_node_table.cpp)
target_link_libraries(us76_node_table PRIVATE simspace_env)
simspace_warnings(us76_node_table)
