# swarm-timing: real-time loop timing of the simulator and N agents beside
# same-run baselines. The library (swarm_timing) also serves
# swarm-bench-system and the timing tests: running a scenario through
# swarm-launch while sampling /proc, reading the run's log, the
# nothing-lost audit, the baselines.
add_library(swarm_timing
  proc_stats.cpp
  udp_counters.cpp
  samples.cpp
  loop_baseline.cpp
  lcm_round_trip.cpp
  run_log.cpp
  log_audit.cpp
  launch_run.cpp
  agent_figures.cpp
  timing_run.cpp
  timing_output.cpp)
target_include_directories(swarm_timing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_timing PUBLIC swarm_process swarm_logio swarm_bridge swarm_scenario swarm_common
                      nlohmann_json::nlohmann_json Threads::Threads)

add_executable(swarm-timing timing_main.cpp)
target_link_libraries(swarm-timing PRIVATE swarm_timing CLI11::CLI11)
target_compile_definitions(swarm-timing PRIVATE SWARM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
# The processes it runs.
add_dependencies(swarm-timing swarm-launch swarm-sim swarm-agent swarm-report)
install(TARGETS swarm-timing)
