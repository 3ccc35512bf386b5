# swarm-faults: runs the fault suite (ctest -L faults) and prints the table
# from the JSON rows the fault tests write (fault_table: pure, tested in
# tests/faults).
add_library(swarm_fault_table fault_table.cpp)
target_include_directories(swarm_fault_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(swarm_fault_table PUBLIC nlohmann_json::nlohmann_json)

add_executable(swarm-faults faults_main.cpp)
target_link_libraries(swarm-faults PRIVATE swarm_process swarm_fault_table CLI11::CLI11)
install(TARGETS swarm-faults)
