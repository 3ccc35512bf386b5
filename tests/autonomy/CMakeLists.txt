# The agents' brains flown together in one process (label unit): what the
# brain decides about other drones, on the shipped scenarios.
swarm_add_gtest(NAME autonomy_test SOURCES failed_neighbour_test.cpp LIBS swarm_autonomy)
target_compile_definitions(autonomy_test PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
