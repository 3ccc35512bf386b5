# The run's children (start, reap, stop in order), on tools/process.
add_library(swarm_supervisor supervisor.cpp)
target_include_directories(swarm_supervisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_supervisor PUBLIC swarm_process)

add_executable(swarm-launch launch_main.cpp launch_options.cpp launch_run.cpp event_log.cpp after_flight.cpp
                            launch_timing.cpp run_validation.cpp logger_warmup.cpp recorder_check.cpp
                            agent_command.cpp port_wait.cpp recorder_ready.cpp)
target_link_libraries(swarm-launch PRIVATE swarm_supervisor swarm_logio swarm_lcm_tools swarm_scenario swarm_dynamics swarm_world swarm_bridge
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS swarm-launch)

# Preloaded into the stock lcm-logger so a burst never overflows LCM's default
# 30-message subscription queue (see lcm_queue_shim.c).
add_library(swarm_lcm_queue_shim SHARED lcm_queue_shim.c)
target_link_libraries(swarm_lcm_queue_shim PRIVATE PkgConfig::LCM ${CMAKE_DL_LIBS})
set_target_properties(swarm_lcm_queue_shim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SWARM_BIN_DIR})
add_dependencies(swarm-launch swarm_lcm_queue_shim swarm-record)
install(TARGETS swarm_lcm_queue_shim)
