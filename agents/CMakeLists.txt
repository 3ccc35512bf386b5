# swarm-agent: thin process around the pure agent brain (core/autonomy).
add_executable(swarm-agent agent_main.cpp agent_node.cpp)
target_link_libraries(swarm-agent PRIVATE swarm_autonomy swarm_scenario swarm_bridge swarm_conversions CLI11::CLI11)
install(TARGETS swarm-agent)
