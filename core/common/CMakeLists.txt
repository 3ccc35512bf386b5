# Shared pure helpers: strict config reading, histograms, the sequence-number rule. No middleware, no clock.
add_library(swarm_common config.cpp histogram.cpp sequence_tracker.cpp)
target_include_directories(swarm_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(swarm_common PUBLIC yaml-cpp)
