// Translation between the core's types and the LCM messages, both ways, in
// one place: the simulator's (fleet, sensing, events, run info) and the
// agent's (poses, affine parameters, commands, sensing). The only code that
// knows both sides; the enums cast here are tied to the LCM constants by
// static_asserts in conversions.cpp.
#pragma once

#include "autonomy/agent_loop.hpp"
#include "scenario/scenario.hpp"
#include "simulation/drone_sense.hpp"
#include "simulation/fleet.hpp"
#include "simulation/sim_core.hpp"
#include "swarmmsg/drone_sense_t.hpp"
#include "swarmmsg/affine_t.hpp"
#include "swarmmsg/agent_pose_t.hpp"
#include "swarmmsg/command_t.hpp"
#include "swarmmsg/drone_state_t.hpp"
#include "swarmmsg/range_scan_t.hpp"
#include "swarmmsg/run_info_t.hpp"
#include "swarmmsg/sim_event_t.hpp"
#include "swarmmsg/sim_tick_t.hpp"

namespace swarm::bridge {

using autonomy::toUtime;

/// The whole SENSE message of one drone (state and scan), field by field.
void toSenseMsg(const simulation::DroneSense& d, swarmmsg::drone_sense_t& out);
simulation::Command fromCommandMsg(const swarmmsg::command_t& m);
swarmmsg::sim_event_t toEventMsg(const simulation::FleetEvent& e, int64_t tick, double t_s);
/// The agent's side of a SENSE message; false when its parts disagree (ids, ticks).
bool fromSenseMsg(const swarmmsg::drone_sense_t& m, simulation::DroneSense& out);
swarmmsg::command_t toCommandMsg(const simulation::Command& c, int drone_id, int64_t utime);
swarmmsg::agent_pose_t toPoseMsg(const autonomy::PoseMessage& p);
autonomy::PoseMessage fromPoseMsg(const swarmmsg::agent_pose_t& m);
swarmmsg::affine_t toAffineMsg(const autonomy::AffineMessage& a);
autonomy::AffineMessage fromAffineMsg(const swarmmsg::affine_t& m);
/// The simulator's tick message (the end-of-run tick has running false).
swarmmsg::sim_tick_t toTickMsg(int64_t tick, double t_s, int64_t wall_utime, double dt_control_s, bool lockstep,
                               bool running);
/// The run's own events, beside the fleet's: an agent the lockstep barrier no
/// longer waits for (it missed `a.misses` ticks of lockstep_timeout_s each),
/// one that answers again, and the end of the run.
swarmmsg::sim_event_t toAgentLostEvent(const simulation::SimCore::LostAgent& a, int64_t tick, double t_s,
                                       double lockstep_timeout_s);
swarmmsg::sim_event_t toAgentRejoinedEvent(int id, int64_t tick, double t_s);
swarmmsg::sim_event_t toRunEndEvent(int64_t tick, double t_s, bool interrupted);
swarmmsg::run_info_t toRunInfo(const scenario::ScenarioSpec& spec, const std::string& world_path, double body_radius_m);

}  // namespace swarm::bridge
