# The simulated fleet (vehicles, command checks, failsafe, disturbance,
# collisions, sensing). Pure: no LCM, no clock.
swarm_pure_library(swarm_simulation SOURCES fleet.cpp disturbance.cpp sim_core.cpp
                   LIBS swarm_dynamics swarm_world swarm_scenario swarm_common Eigen3::Eigen)
