# swarm-record: the project's recorder (stock LCM log format, the linked
# liblcm; in lockstep it answers the simulator's barrier).
add_library(swarm_record answer_ledger.cpp tick_decode.cpp scan_thinning.cpp)
target_include_directories(swarm_record PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_record PUBLIC swarm_bridge)

add_executable(swarm-record record_main.cpp)
target_link_libraries(swarm-record PRIVATE swarm_process swarm_record swarm_bridge swarm_logio swarm_scenario CLI11::CLI11)
install(TARGETS swarm-record)
