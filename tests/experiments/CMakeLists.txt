# The paper's experiments (config/experiments.yaml) through the real system,
# one ctest entry per experiment, each in its own namespaces: lockstep
# (label experiments) and real time (label slow: 40-60 s each, skipped in CI).
add_executable(experiments_test experiments_test.cpp)
target_link_libraries(experiments_test PRIVATE swarm_systest yaml-cpp GTest::gtest GTest::gtest_main)
add_dependencies(experiments_test swarm-launch swarm-sim swarm-agent swarm-report)

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/experiments.yaml)
file(STRINGS ${PROJECT_SOURCE_DIR}/config/experiments.yaml lines REGEX "scenario: *[a-z0-9_]+")
foreach(line ${lines})
  string(REGEX MATCH "scenario: *([a-z0-9_]+)" _ "${line}")
  set(name ${CMAKE_MATCH_1})
  add_test(NAME experiment_${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh $<TARGET_FILE:experiments_test>
                   --gtest_filter=Experiments/Paper.Experiment/${name})
  set_tests_properties(experiment_${name} PROPERTIES LABELS "experiments" TIMEOUT 300
                       ENVIRONMENT "SWARM_EXPERIMENT_MODE=lockstep" FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
  add_test(NAME experiment_${name}_realtime
           COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh $<TARGET_FILE:experiments_test>
                   --gtest_filter=Experiments/Paper.Experiment/${name})
  set_tests_properties(experiment_${name}_realtime PROPERTIES LABELS "experiments;slow" TIMEOUT 300
                       ENVIRONMENT "SWARM_EXPERIMENT_MODE=realtime" FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
endforeach()
add_test(NAME experiment_virtual_leaders_claim
         COMMAND ${PROJECT_SOURCE_DIR}/tests/netns_run.sh $<TARGET_FILE:experiments_test>
                 --gtest_filter=Claim.VirtualLeadersKeepTheShapeBetterThanRealOnes)
set_tests_properties(experiment_virtual_leaders_claim PROPERTIES LABELS "experiments" TIMEOUT 300
                     ENVIRONMENT "SWARM_EXPERIMENT_MODE=lockstep" FAIL_REGULAR_EXPRESSION "${SWARM_NO_TEST_RAN}")
