swarm_add_gtest(NAME record_test SOURCES answer_ledger_test.cpp scan_thinning_test.cpp LIBS swarm_record)

# swarm-record as a process on LCM, in its own network namespace: what the log holds.
add_executable(recorder_log_test recorder_log_test.cpp)
target_link_libraries(recorder_log_test PRIVATE report_test_support PkgConfig::LCM GTest::gtest GTest::gtest_main)
target_compile_definitions(recorder_log_test PRIVATE SWARM_RECORD_BIN="$<TARGET_FILE:swarm-record>"
                           SWARM_SCENARIO="${PROJECT_SOURCE_DIR}/config/scenarios/paper_free_space.yaml")
add_dependencies(recorder_log_test swarm-record)
add_test(NAME recorder_log_netns COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../netns_run.sh $<TARGET_FILE:recorder_log_test>)
set_tests_properties(recorder_log_netns PROPERTIES LABELS system TIMEOUT 60)
