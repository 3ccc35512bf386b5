# swarm-netfault: the seeded fault-injecting relay between network namespaces
# (loss, delay, jitter, duplication, reordering), and netns.sh, the namespace
# setup it and the fault tests use. The fault model is a small library of its
# own so that tests/faults can check it without sockets.
add_library(swarm_netfault_model fault_model.cpp)
target_include_directories(swarm_netfault_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(swarm-netfault netfault_main.cpp relay.cpp)
target_link_libraries(swarm-netfault PRIVATE swarm_process swarm_netfault_model swarm_wire CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS swarm-netfault)
install(PROGRAMS netns.sh DESTINATION share/swarm/netfault)
