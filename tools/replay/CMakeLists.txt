add_executable(swarm-replay-agent replay_main.cpp paced_player.cpp)
target_link_libraries(swarm-replay-agent PRIVATE swarm_process swarm_logio swarm_lcm_tools swarm_bridge swarm_scenario CLI11::CLI11)
install(TARGETS swarm-replay-agent)
add_dependencies(swarm-replay-agent swarm_lcm_queue_shim)
