# swarm-bench-system: the scale sweep. N agent processes in real time with
# range sensing (through swarm-timing's library: swarm-launch, /proc, the
# log), then the same N in lockstep.
add_executable(swarm-bench-system main.cpp sweep.cpp sweep_table.cpp)
target_link_libraries(swarm-bench-system PRIVATE swarm_timing CLI11::CLI11)
target_compile_definitions(swarm-bench-system PRIVATE SWARM_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/config/scenarios")
add_dependencies(swarm-bench-system swarm-launch swarm-sim swarm-agent swarm-report)
install(TARGETS swarm-bench-system)

# swarm-bench-summary: tools/swarm-bench's one table from every benchmark's JSON.
add_executable(swarm-bench-summary summary_main.cpp)
target_link_libraries(swarm-bench-summary PRIVATE swarm_process nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS swarm-bench-summary)
