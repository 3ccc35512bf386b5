// What the simulator sends one physical drone each control tick: its state
// and its sensor readings, at the precision of the wire (drone_sense_t), so
// that an agent fed in one process (the in-process swarm) and one fed over
// the bus see the same bits. The bridge converts it to and from the message
// field by field without loss.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <vector>

#include "world/range_sensor.hpp"

namespace swarm::simulation {

/// Another drone seen by relative sensing, in the wire's single precision.
struct NearbySense {
  int id = 0;
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();  // [m]
  Eigen::Vector3f v_W = Eigen::Vector3f::Zero();  // [m/s]
};

struct DroneSense {
  int64_t tick = 0;
  double t_s = 0;                                  // [s] t_k = tick * dt_control
  int drone_id = 0;
  // State (drone_state_t).
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero(), v_W = Eigen::Vector3d::Zero(), a_W = Eigen::Vector3d::Zero();
  std::array<double, 4> q_WB{1, 0, 0, 0};          // (w, x, y, z) as sent: the receiver normalises
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  // [rad/s]
  std::array<float, 4> motor_rad_s{};              // [rad/s]
  float clearance_m = 10.f;                        // [m]
  int mode = 0;                                    // DroneMode
  bool collided = false;
  int64_t last_cmd_seq = -1, last_cmd_tick = -1;
  // Range scan (range_scan_t).
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();  // [m]
  float max_range_m = 0;                               // [m]
  std::vector<world::BeamReading> beams;
  float detect_range_m = 0;                            // [m]
  std::vector<NearbySense> nearby;
};

}  // namespace swarm::simulation
