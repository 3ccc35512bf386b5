# The agent's decision-making for every role (pilot, virtual leader, leader,
# follower) as a pure step function. No LCM, no clock.
swarm_pure_library(swarm_autonomy SOURCES brain.cpp mission.cpp agent_loop.cpp in_process_swarm.cpp
                   LIBS swarm_scenario swarm_formation swarm_dynamics swarm_simulation swarm_common Eigen3::Eigen)
