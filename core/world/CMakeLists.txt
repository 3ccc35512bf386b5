# Obstacle world (OctoMap), range sensing and collision (FCL). Pure library:
# no middleware, no clock. Users include "world/<header>.hpp".
# OctoMap ships variables, not a target. FCL's own pkg-config flags force
# -std=c++11, so only its CMake target is used.
swarm_pure_library(swarm_world
  SOURCES
  bt_file.cpp
  forest.cpp
  voxelize.cpp
  world_spec.cpp
  occupancy_grid.cpp
  surface_index.cpp
  world.cpp
  ray_cast.cpp
  beam_pattern.cpp
  range_sensor.cpp
  collision.cpp
  LIBS swarm_common Eigen3::Eigen ${OCTOMAP_LIBRARIES} fcl)
target_include_directories(swarm_world SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
