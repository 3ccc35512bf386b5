# swarm_dynamics: QUAD-X rigid-body model (paper section 2.1), RK4, mixer, inner loop (vehicle
# side) and outer loop (agent side). Pure: Eigen and the strict config reader only; no LCM, no clock.
swarm_pure_library(swarm_dynamics
  SOURCES
  airframe.cpp
  mixer.cpp
  quadrotor_model.cpp
  attitude_controller.cpp
  vehicle.cpp
  outer_loop.cpp
  LIBS swarm_common Eigen3::Eigen)
