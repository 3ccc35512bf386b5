# Child processes for the tools and the tests: spawn (with the child bound to
# its parent's life), wait, stop, run and capture.
add_library(swarm_process child_process.cpp)
target_include_directories(swarm_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
