# Unit tests of the agent process's pure parts (no LCM, no clock).
swarm_add_gtest(NAME loop_stats_test SOURCES loop_stats_test.cpp LIBS swarm_common)
target_include_directories(loop_stats_test PRIVATE ${PROJECT_SOURCE_DIR}/agents)
