# swarm-world: build a world description, report it, save it as .bt, or
# export its occupied cells as boxes for swarm-view (swarm_world_boxes).
add_library(swarm_world_boxes box_export.cpp)
target_include_directories(swarm_world_boxes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_world_boxes PUBLIC swarm_world PRIVATE nlohmann_json::nlohmann_json)
add_executable(swarm-world main.cpp world_report.cpp)
target_link_libraries(swarm-world PRIVATE swarm_world swarm_world_boxes CLI11::CLI11)
install(TARGETS swarm-world RUNTIME DESTINATION bin)
