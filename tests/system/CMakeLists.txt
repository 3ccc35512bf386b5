# System tests: the real binaries over real LCM multicast, each ctest entry in
# its own private network + PID namespace (tests/netns_run.sh).
add_library(swarm_systest run_helpers.cpp)
target_include_directories(swarm_systest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_systest PUBLIC swarm_process swarm_logio nlohmann_json::nlohmann_json)
target_compile_definitions(swarm_systest PUBLIC
  SWARM_BIN_DIR="${SWARM_BIN_DIR}"
  SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SWARM_TEST_OUT_DIR="${CMAKE_BINARY_DIR}/test-runs")

add_executable(launch_test launch_test.cpp)
target_link_libraries(launch_test PRIVATE swarm_systest GTest::gtest GTest::gtest_main)
add_dependencies(launch_test swarm-launch swarm-sim swarm-agent swarm-report)

# swarm_add_system_test(<binary> <gtest filter> <labels> [timeout])
function(swarm_add_system_test target filter labels timeout)
  string(REPLACE "." "_" name "${target}.${filter}")
  add_test(NAME ${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh $<TARGET_FILE:${target}> --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout} FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
endfunction()

swarm_add_system_test(launch_test Launch.LockstepFormationConverges "system" 300)
swarm_add_system_test(launch_test Launch.RealtimeFormationConverges "system" 300)
swarm_add_system_test(launch_test Launch.LockstepRunsAreDeterministic "system" 300)
swarm_add_system_test(launch_test Launch.RecorderBarrierLeavesTheFlightUnchanged "system" 300)
swarm_add_system_test(launch_test Launch.CtrlCStopsEverything "system" 120)
swarm_add_system_test(launch_test Launch.KilledAgentIsReportedRestartedAndRejoins "system" 300)
swarm_add_system_test(launch_test Launch.BadScenariosStopBeforeAnyProcessStarts "system" 120)
swarm_add_system_test(launch_test Launch.AuthKeyFlagSignsEveryPoseCommandAndAffine "system" 180)

# Issue 13: the build's own recorder whatever PATH offers, and every channel
# of a 150 s lockstep flight audited against the log.
add_executable(log_audit_test log_audit_test.cpp)
target_link_libraries(log_audit_test PRIVATE swarm_systest swarm_lcm_tools GTest::gtest GTest::gtest_main)
add_dependencies(log_audit_test swarm-launch swarm-sim swarm-agent)
swarm_add_system_test(log_audit_test LogAudit.RecorderThatCannotTakeTheQueueShimStopsTheLaunch "system" 120)
swarm_add_system_test(log_audit_test LogAudit.PaperSevenLockstepLogCompleteOnEveryChannel "system" 240)

add_executable(replay_test replay_test.cpp)
target_link_libraries(replay_test PRIVATE swarm_systest GTest::gtest GTest::gtest_main)
add_dependencies(replay_test swarm-launch swarm-sim swarm-agent swarm-replay-agent)
swarm_add_system_test(replay_test Replay.UnchangedAgentReproducesItsRecordedCommands "system" 300)

# Issue 16: the same flight through the processes and in one process, bit for bit.
add_executable(two_ways_test two_ways_test.cpp)
target_link_libraries(two_ways_test PRIVATE swarm_systest swarm_autonomy swarm_wire swarm_lcmtypes GTest::gtest GTest::gtest_main)
add_dependencies(two_ways_test swarm-launch swarm-sim swarm-agent swarm-record)
swarm_add_system_test(two_ways_test TwoWays.PaperSevenAgentsFlyTheSameInProcessAndOverLcm "system" 300)
swarm_add_system_test(two_ways_test TwoWays.ThirtyAgentGridFliesTheSameInProcessAndOverLcm "system" 400)
