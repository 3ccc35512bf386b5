# The agents' brains (label unit): AgentBrain::step on hand-built inputs, and
# flown together in one process on the shipped scenarios.
swarm_add_gtest(NAME autonomy_test SOURCES failed_neighbour_test.cpp brain_test.cpp wind_test.cpp LIBS swarm_autonomy)
target_compile_definitions(autonomy_test PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
