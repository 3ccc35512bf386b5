// The messages of a synthetic run, built as the simulator and the agents
// publish them: the one place both synthetic-log writers (the render's
// parametric runs here, the report tests' scripted run with known answers in
// tests/report/synthetic_run.cpp) make states, sense messages, ticks and
// poses, and encode them.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::synth {

/// The LCM encoding of `msg` (fingerprint first).
template <class Msg>
std::vector<uint8_t> encoded(const Msg& msg) {
  std::vector<uint8_t> bytes(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

/// A flying drone's ground truth at tick k: level (q = identity), having
/// applied the command of tick k-1.
swarmmsg::drone_state_t flyingState(int64_t tick, int64_t utime, int drone_id, const Eigen::Vector3d& p_W,
                                    const Eigen::Vector3d& v_W, float clearance_m);

/// An empty scan of that drone and tick: beams are appended with addBeam().
swarmmsg::range_scan_t emptyScan(const swarmmsg::drone_state_t& state, float max_range_m);

/// Appends one beam (direction, measured range, STATUS_*, hit point).
void addBeam(swarmmsg::range_scan_t& scan, const Eigen::Vector3f& dir_W, float range_m, int8_t status,
             const Eigen::Vector3f& hit_W);

/// SWARM_SENSE_<id>: the state and the scan of one drone and tick.
swarmmsg::drone_sense_t senseOf(const swarmmsg::drone_state_t& state, const swarmmsg::range_scan_t& scan);

/// SWARM_TICK of a lockstep run.
swarmmsg::sim_tick_t lockstepTick(int64_t tick, int64_t utime, int64_t wall_utime, int32_t dt_control_us, bool running);

/// An airborne agent's shared pose (seq = tick).
swarmmsg::agent_pose_t airbornePose(int64_t tick, int64_t utime, int agent_id, int8_t role, const Eigen::Vector3d& p_W,
                                    const Eigen::Vector3d& v_W);

/// The pilot's parameters with A = I (seq = tick).
swarmmsg::affine_t identityAffine(int64_t tick, int64_t utime, int source_id, int dimension, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& b_dot);

}  // namespace swarm::synth
