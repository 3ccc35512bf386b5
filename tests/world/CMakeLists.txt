# Unit tests of swarm_world (obstacle world, range sensor, collisions).
swarm_add_gtest(NAME world_test
  SOURCES
    world_spec_test.cpp
    shipped_worlds_test.cpp
    bt_file_test.cpp
    world_build_test.cpp
    occupancy_grid_test.cpp
    ray_cast_test.cpp
    range_sensor_test.cpp
    collision_test.cpp
  LIBS swarm_world)
# The shipped worlds are loaded and checked by shipped_worlds_test.cpp.
target_compile_definitions(world_test PRIVATE
  SWARM_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/worlds")
# swarm-world --export-boxes: the boxes swarm-view draws for the run's world.bt.
swarm_add_gtest(NAME world_boxes_test SOURCES world_boxes_test.cpp LIBS swarm_world_boxes swarm_world nlohmann_json::nlohmann_json)
