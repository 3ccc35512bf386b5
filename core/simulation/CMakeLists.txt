# The simulated fleet (vehicles, command checks, failsafe, disturbance,
# collisions, sensing). Pure: no LCM, no clock.
add_library(swarm_simulation fleet.cpp disturbance.cpp sim_core.cpp)
target_include_directories(swarm_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swarm_simulation PUBLIC swarm_dynamics swarm_world swarm_scenario swarm_common Eigen3::Eigen)
