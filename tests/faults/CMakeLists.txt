# Fault tests (label faults): the real processes under process, network and
# multi-host faults, each ctest entry in its own private network + PID
# namespace (tests/netns_run.sh), where it builds what it needs (namespaces,
# bridge, relay: tools/netfault). Each writes one JSON result row to
# $SWARM_FAULT_RESULTS_DIR (default <build>/fault-results); swarm-faults
# (tools/faults) runs the label and prints the table.
add_library(swarm_faulttest fault_support.cpp fault_timeline.cpp)
target_include_directories(swarm_faulttest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_faulttest PUBLIC swarm_systest swarm_logio swarm_scenario swarm_wire PkgConfig::LCM
                      nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(swarm_faulttest PUBLIC
  SWARM_FAULT_RESULTS_DEFAULT="${CMAKE_BINARY_DIR}/fault-results")

# The relay's seeded fault model on its own (no sockets): fast, also unit.
swarm_add_gtest(NAME fault_model_test SOURCES fault_model_test.cpp LIBS swarm_netfault_model LABELS "unit;faults")
swarm_add_gtest(NAME fault_table_test SOURCES fault_table_test.cpp LIBS swarm_fault_table LABELS "unit;faults")

set(SWARM_FAULT_BINARIES swarm-launch swarm-sim swarm-agent swarm-report swarm-netfault swarm_lcm_queue_shim)
foreach(t process_faults_test network_faults_test multi_host_test)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE swarm_faulttest GTest::gtest GTest::gtest_main)
  add_dependencies(${t} ${SWARM_FAULT_BINARIES})
endforeach()

# swarm_add_fault_test(<binary> <gtest filter> <timeout [s]>)
function(swarm_add_fault_test target filter timeout)
  string(REPLACE "." "_" name "${target}.${filter}")
  add_test(NAME ${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh $<TARGET_FILE:${target}> --gtest_filter=${filter})
  set_tests_properties(${name} PROPERTIES LABELS "faults" TIMEOUT ${timeout} FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
endfunction()

swarm_add_fault_test(process_faults_test ProcessFaults.KilledFollowerFailsafesRestartsAndRejoins 180)
swarm_add_fault_test(process_faults_test ProcessFaults.KilledPilotIsReplacedBySuccessor 180)
swarm_add_fault_test(process_faults_test ProcessFaults.KilledSimulatorStopsEveryAgent 120)
swarm_add_fault_test(process_faults_test ProcessFaults.KilledFrontFollowerIsAvoided 180)
foreach(f Loss5Percent Loss20Percent Delay20msJitter Delay50msJitter Duplication Reordering Loss10PercentDelay20ms)
  swarm_add_fault_test(network_faults_test NetworkFaults.${f} 150)
endforeach()
swarm_add_fault_test(multi_host_test MultiHost.ThreeHostsFlyPartitionAndHeal 180)
include(${CMAKE_CURRENT_SOURCE_DIR}/bad_input.cmake)

# Nothing lost: the stock logger's log against the processes' own counts,
# with the timing tool's audit (tools/timing, swarm_timing).
if(TARGET swarm_timing)
  add_executable(nothing_lost_test nothing_lost_test.cpp)
  target_link_libraries(nothing_lost_test PRIVATE swarm_faulttest swarm_timing GTest::gtest GTest::gtest_main)
  add_dependencies(nothing_lost_test ${SWARM_FAULT_BINARIES})
  swarm_add_fault_test(nothing_lost_test NothingLost.LoggerHoldsEveryPublishedMessage 240)
  swarm_add_fault_test(nothing_lost_test NothingLost.HundredAgentsHoldRealTimeAndReportExactlyWhatTheLogLacks 300)
  # 100 real-time agent processes take both cores: ctest runs nothing beside
  # it (a real-time test next to it misses its deadlines on the load, not on
  # its own behaviour: the multi-host partition row failed that way under -j 2).
  set_tests_properties(nothing_lost_test_NothingLost_HundredAgentsHoldRealTimeAndReportExactlyWhatTheLogLacks
                       PROPERTIES PROCESSORS 2)
endif()
