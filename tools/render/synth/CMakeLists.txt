# Synthetic runs (LCM logs as the simulator and agents would write them) and
# synthetic worlds (.bt), for the render tests and swarm-bench-render.
add_library(swarm_render_synth synthetic_run.cpp run_messages.cpp synthetic_world.cpp)
target_include_directories(swarm_render_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_include_directories(swarm_render_synth SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(swarm_render_synth PUBLIC swarm_logio Eigen3::Eigen PRIVATE ${OCTOMAP_LIBRARIES})
