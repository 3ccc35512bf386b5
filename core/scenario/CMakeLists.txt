# Scenario files: one strict loader for every process. Pure.
add_library(swarm_scenario scenario.cpp lattice.cpp)
target_include_directories(swarm_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swarm_scenario PUBLIC swarm_formation swarm_world swarm_common Eigen3::Eigen)
