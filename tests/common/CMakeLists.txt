# Unit tests of the shared pure helpers (core/common).
swarm_add_gtest(NAME sequence_tracker_test SOURCES sequence_tracker_test.cpp LIBS swarm_common)
swarm_add_gtest(NAME histogram_test SOURCES histogram_test.cpp LIBS swarm_common)
