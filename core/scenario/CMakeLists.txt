# Scenario files: one strict loader for every process. Pure.
swarm_pure_library(swarm_scenario SOURCES scenario.cpp lattice.cpp
                   LIBS swarm_formation swarm_world swarm_common Eigen3::Eigen)
