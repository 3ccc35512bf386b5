# swarm-sim: thin process around the pure fleet (core/simulation).
add_executable(swarm-sim sim_main.cpp sim_node.cpp command_latency.cpp recorder_barrier.cpp sim_clock.cpp sim_status.cpp)
target_link_libraries(swarm-sim PRIVATE swarm_process swarm_simulation swarm_scenario swarm_bridge swarm_scenario_bus swarm_conversions CLI11::CLI11)
install(TARGETS swarm-sim)
