# Unit tests of the formation library (label unit, link only swarm_formation),
# and a small integration test of the swarm-stress tool.
swarm_add_gtest(NAME formation_test
  SOURCES formation_spec_test.cpp stress_test.cpp affine_test.cpp laws_test.cpp leader_law_test.cpp
          avoidance_test.cpp virtual_leader_test.cpp closed_loop.cpp shape_planner_test.cpp
  LIBS swarm_formation)
target_compile_definitions(formation_test PRIVATE
  SWARM_FORMATIONS_DIR="${PROJECT_SOURCE_DIR}/config/formations"
  SWARM_FORMATION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Runs the built swarm-stress on shipped and infeasible files; nlohmann_json only parses its output.
swarm_add_gtest(NAME formation_stress_tool_test SOURCES stress_tool_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(formation_stress_tool_test swarm-stress)
target_compile_definitions(formation_stress_tool_test PRIVATE
  SWARM_STRESS_BIN="$<TARGET_FILE:swarm-stress>"
  SWARM_FORMATIONS_DIR="${PROJECT_SOURCE_DIR}/config/formations"
  SWARM_FORMATION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
