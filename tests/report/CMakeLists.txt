# swarm-report tests.
#   unit    the metric code (swarm_report) against known answers: no processes, no LCM traffic
#   system  the swarm-report binary on a synthetic log with known geometry, and the same log
#           replayed by the stock lcm-logplayer into `swarm-report --listen` inside a private
#           network namespace (tests/netns_run.sh), compared with the file-based metrics
#   faults  bad input: truncated, corrupt, foreign, empty, missing, garbage counts
add_library(report_test_support STATIC synthetic_run.cpp test_process.cpp)
target_include_directories(report_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(report_test_support PUBLIC swarm_process swarm_logio swarm_render_synth nlohmann_json::nlohmann_json)

swarm_add_gtest(NAME report_metrics_test
  SOURCES formation_error_test.cpp series_analysis_test.cpp collision_episodes_test.cpp
          status_totals_test.cpp run_accumulator_test.cpp
          obstacle_footprint_test.cpp plot_outputs_test.cpp
  LIBS swarm_report report_test_support)

# The launcher's per-channel log audit against logs with known losses.
swarm_add_gtest(NAME channel_audit_test SOURCES channel_audit_test.cpp LIBS swarm_logio nlohmann_json::nlohmann_json)

# Tests that run the binary find it through a compiled-in absolute path.
foreach(t report_cli_test report_bad_input_test)
  if(t STREQUAL report_cli_test)
    set(label system)
  else()
    set(label faults)
  endif()
  swarm_add_gtest(NAME ${t} SOURCES ${t}.cpp LIBS swarm_report report_test_support LABELS ${label})
  target_compile_definitions(${t} PRIVATE SWARM_REPORT_BIN="$<TARGET_FILE:swarm-report>")
  add_dependencies(${t} swarm-report)
endforeach()

# The replay runs as one test inside its own network namespace, so its
# multicast traffic cannot leave the machine or meet a parallel test's.
add_executable(report_replay_test report_replay_test.cpp)
target_link_libraries(report_replay_test PRIVATE report_test_support swarm_lcm_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(report_replay_test PRIVATE SWARM_REPORT_BIN="$<TARGET_FILE:swarm-report>")
add_dependencies(report_replay_test swarm-report)
add_test(NAME report_replay_netns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../netns_run.sh $<TARGET_FILE:report_replay_test>)
set_tests_properties(report_replay_netns PROPERTIES LABELS system TIMEOUT 60)
