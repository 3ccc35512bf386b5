# swarm-agent: thin process around the pure agent brain (core/autonomy).
add_executable(swarm-agent agent_main.cpp agent_node.cpp tick_clock.cpp)
target_link_libraries(swarm-agent PRIVATE swarm_process swarm_autonomy swarm_scenario swarm_bridge swarm_scenario_bus swarm_conversions CLI11::CLI11)
install(TARGETS swarm-agent)
