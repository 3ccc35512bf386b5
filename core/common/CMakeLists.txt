# Shared pure helpers: strict config reading, histograms, the sequence-number rule. No middleware, no clock.
swarm_pure_library(swarm_common SOURCES config.cpp histogram.cpp sequence_tracker.cpp LIBS yaml-cpp)
