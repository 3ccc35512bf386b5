# swarm_wire: channel names and LCM URL / port rules. No LCM, no I/O, so the
# pure scenario loader can choose a URL with it.
add_library(swarm_wire channels.cpp lcm_url.cpp)
target_include_directories(swarm_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

# The LCM bridge every process links: the Bus (strict decode, counters, deep
# queues, optional HMAC signing, the direct receive path) and the process
# runtime (clocks, signals, real-time scheduling). The pure cores never link this.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_library(swarm_bridge bus.cpp auth.cpp runtime.cpp payload_guard.cpp message_checks.cpp udpm_receiver.cpp
                         publish_report.cpp)
target_include_directories(swarm_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swarm_bridge PUBLIC swarm_wire swarm_lcmtypes PkgConfig::LCM PkgConfig::SODIUM Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)

# Conversions between the core's types and the LCM messages, both ways (the
# simulator's and the agent's), with the static_asserts that tie the core's
# enums to the LCM constants.
add_library(swarm_conversions conversions.cpp)
target_include_directories(swarm_conversions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swarm_conversions PUBLIC swarm_lcmtypes swarm_autonomy swarm_simulation swarm_scenario)

# The bus of a scenario's process: the scenario's URL and signing (the one
# place `security:` becomes an Authenticator).
add_library(swarm_scenario_bus scenario_bus.cpp)
target_link_libraries(swarm_scenario_bus PUBLIC swarm_bridge swarm_scenario)
