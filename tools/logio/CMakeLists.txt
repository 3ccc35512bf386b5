# Reading runs back: a damage-tolerant LCM log reader/writer and a decoder
# from raw events to typed swarm messages. Shared by swarm-report, swarm-render
# and the replay tools.
add_library(swarm_logio log_reader.cpp run_decoder.cpp log_drain.cpp channel_audit.cpp)
target_include_directories(swarm_logio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_logio PUBLIC swarm_bridge swarm_lcmtypes nlohmann_json::nlohmann_json)
