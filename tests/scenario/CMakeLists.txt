# The scenario loader and the generated scale formations (label unit).
swarm_add_gtest(NAME scenario_test SOURCES scenario_loader_test.cpp lattice_rigidity_test.cpp LIBS swarm_scenario)
target_compile_definitions(scenario_test PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The same rigidity check for N = 100 and 150 of scale_grid: ~45 s of stress
# design, so labelled slow (ctest -LE slow leaves it out).
swarm_add_gtest(NAME lattice_large_test SOURCES lattice_rigidity_test.cpp LIBS swarm_scenario LABELS "unit;slow")
target_compile_definitions(lattice_large_test PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SWARM_LATTICE_LARGE)
