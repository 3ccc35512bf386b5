# Formation control: formation description, stress-matrix design and checks,
# affine targets and maneuvers, the paper's leader/follower laws, avoidance
# terms and virtual leaders. Pure library: Eigen + swarm_common (strict YAML),
# no middleware, no clock (time is always an argument).
swarm_pure_library(swarm_formation
  SOURCES
  formation_spec.cpp
  formation_writer.cpp
  stress_space.cpp
  stress_optimizer.cpp
  stress.cpp
  affine.cpp
  affine_trajectory.cpp
  command_limits.cpp
  follower_law.cpp
  leader_law.cpp
  gains_config.cpp
  avoidance.cpp
  avoidance_config.cpp
  virtual_leader.cpp
  safety_filter.cpp
  shape_planner.cpp
  wing_span.cpp
  LIBS swarm_common Eigen3::Eigen)
