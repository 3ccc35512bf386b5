# swarm-inject: bad messages onto a running swarm (bad-input tests, fuzz seeds).
# swarm_inject is the pure message maker the tests and fuzzers share.
add_library(swarm_inject bad_messages.cpp)
target_include_directories(swarm_inject PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_inject PUBLIC swarm_bridge swarm_lcmtypes)

add_executable(swarm-inject inject_main.cpp injector_listener.cpp)
target_link_libraries(swarm-inject PRIVATE swarm_inject swarm_scenario swarm_logio CLI11::CLI11
                      nlohmann_json::nlohmann_json)
install(TARGETS swarm-inject)
