# Bad-input and signing fault tests (issue 9, items 4 and 6), included by
# tests/faults/CMakeLists.txt. Paths are relative to this file, so it can be
# included from anywhere after tests/system and the fault support exist.
set(SWARM_BAD_INPUT_DIR ${CMAKE_CURRENT_LIST_DIR})

add_library(swarm_badinput ${SWARM_BAD_INPUT_DIR}/bad_input_support.cpp)
target_include_directories(swarm_badinput PUBLIC ${SWARM_BAD_INPUT_DIR})
target_link_libraries(swarm_badinput PUBLIC swarm_systest swarm_logio swarm_scenario swarm_autonomy
                      nlohmann_json::nlohmann_json)

# No network: the bridge's checks and counters, swarm-inject's messages, and
# the signing of commands, over LCM's in-process memq:// provider.
# Commands go on through the simulator's own conversion (lcmtypes/bridge/conversions.cpp).
swarm_add_gtest(NAME bad_input_checks_test
                SOURCES ${SWARM_BAD_INPUT_DIR}/bad_input_checks_test.cpp
                LIBS swarm_inject swarm_bridge swarm_conversions swarm_simulation swarm_scenario LABELS "unit;faults")
target_compile_definitions(bad_input_checks_test PRIVATE
  SWARM_AIRFRAME="${SWARM_BAD_INPUT_DIR}/../../config/airframes/iris.yaml")

# Flights: the real processes, each ctest entry in its own namespaces.
add_executable(bad_input_flight_test ${SWARM_BAD_INPUT_DIR}/bad_input_soak_test.cpp
               ${SWARM_BAD_INPUT_DIR}/bad_input_commands_test.cpp ${SWARM_BAD_INPUT_DIR}/bad_input_signed_test.cpp)
target_link_libraries(bad_input_flight_test PRIVATE swarm_badinput swarm_faulttest GTest::gtest GTest::gtest_main)
add_dependencies(bad_input_flight_test swarm-launch swarm-sim swarm-agent swarm-report swarm-inject
                 swarm_lcm_queue_shim)
foreach(case BadInputSoak.HundredThousandMessagesOnEveryChannelLeaveTheFlightUnchanged
             BadCommands.NeverReachThePhysics
             Signing.ForgedUnsignedAndReplayedMessagesAreRefusedAndCounted
             Signing.WithoutSigningAForgedCommandTakesOverTheDrone)
  string(REPLACE "." "_" name "bad_input_flight_test.${case}")
  add_test(NAME ${name} COMMAND ${SWARM_BAD_INPUT_DIR}/../netns_run.sh $<TARGET_FILE:bad_input_flight_test>
           --gtest_filter=${case})
  set_tests_properties(${name} PROPERTIES LABELS "faults" TIMEOUT 240 FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
endforeach()
