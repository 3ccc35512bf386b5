# Reading runs back: a damage-tolerant LCM log reader/writer, a decoder from
# raw events to typed swarm messages, and RunTimeline, the one pass every tool
# reads a run with (guard, sequences, per-channel sizes), with the tick
# grouping, the agents' status totals and the formation targets (through
# core/formation's target function) that the tools share. Used by
# swarm-report, swarm-render, swarm-timing, swarm-launch's audit, the replay
# tools and the tests.
add_library(swarm_logio log_reader.cpp run_decoder.cpp run_timeline.cpp log_drain.cpp log_tail.cpp channel_audit.cpp
  status_totals.cpp formation_target.cpp)
target_include_directories(swarm_logio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_logio PUBLIC swarm_bridge swarm_lcmtypes swarm_common swarm_formation Eigen3::Eigen
  nlohmann_json::nlohmann_json)
