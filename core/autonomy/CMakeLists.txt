# The agent's decision-making for every role (pilot, virtual leader, leader,
# follower) as a pure step function. No LCM, no clock.
add_library(swarm_autonomy brain.cpp mission.cpp agent_loop.cpp in_process_swarm.cpp)
target_include_directories(swarm_autonomy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swarm_autonomy PUBLIC swarm_scenario swarm_formation swarm_dynamics swarm_simulation swarm_common Eigen3::Eigen)
