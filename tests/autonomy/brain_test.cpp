// AgentBrain::step fed hand-built Inputs: role succession (a successor takes
// the pilot role after timing.pilot_lost_s times its rank, a lower-ranked one
// does not race), a stale neighbour not used (its affine target stands in,
// Outputs::degraded set), and a neighbour that comes back used only once it
// is within kRejoinTolerance_m (0.5 m) of its target. The staleness age
// itself (neighbour_stale_s) is decided by the caller: checked here through
// InProcessSwarm, which fills NeighbourPose::fresh as the agent process does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "autonomy/brain.hpp"
#include "autonomy/in_process_swarm.hpp"
#include "dynamics/airframe.hpp"
#include "formation/stress.hpp"
#include "scenario/scenario.hpp"

namespace swarm::autonomy {
namespace {

using scenario::Role;

scenario::ScenarioSpec loadPaper() {
  return scenario::loadScenario(std::string(SWARM_SOURCE_DIR) + "/config/scenarios/paper_free_space.yaml");
}

struct Paper {
  scenario::ScenarioSpec spec = loadPaper();
  formation::StressDesign stress = formation::designStress(spec.formation);
  dynamics::Airframe airframe = dynamics::loadAirframeFile(spec.airframe_path);
  AgentBrain make(int id) const { return AgentBrain(spec, stress, airframe, id); }
  double dt() const { return spec.timing.dt_control_s; }
  /// The formation's parameters: nominal shape at altitude, anchored at x0.
  formation::AffineState affine(double x0) const {
    formation::AffineState s;
    s.b = Eigen::Vector3d(x0, 0, spec.mission.altitude_m);
    return s;
  }
  Eigen::Vector3d target(int id, const formation::AffineState& a) const {
    return a.A * spec.formation.nominal[static_cast<size_t>(id - 1)] + a.b;
  }
};

/// Inputs of tick k with the pilot's parameters of tick `affine_tick`.
Inputs inputsAt(const Paper& s, int64_t k, int64_t affine_tick, int source_id = 1) {
  Inputs in;
  in.tick = k;
  in.t_s = static_cast<double>(k) * s.dt();
  in.dt_s = s.dt();
  in.affine.valid = true;
  in.affine.source_id = source_id;
  in.affine.tick = affine_tick;
  in.affine.t_s = static_cast<double>(affine_tick) * s.dt();
  in.affine.s = s.affine(0.0);
  return in;
}

// --- Role succession ---------------------------------------------------------

/// Steps brain `b` through ticks [from, to) with the pilot's last parameters
/// from tick `last_pilot_tick`; returns the first tick it acted as Pilot (-1: never).
int64_t firstPilotTick(const Paper& s, AgentBrain& b, int64_t from, int64_t to, int64_t last_pilot_tick) {
  for (int64_t k = from; k < to; ++k) {
    const Outputs o = b.step(inputsAt(s, k, std::min(k, last_pilot_tick)));
    if (b.actingRole() == Role::Pilot) {
      EXPECT_TRUE(o.has_affine) << "an acting pilot publishes the formation's parameters";
      return k;
    }
    EXPECT_FALSE(o.has_affine) << "tick " << k;
  }
  return -1;
}

TEST(BrainSuccession, TheSuccessorTakesOverAfterPilotLostSeconds) {
  const Paper s;
  ASSERT_EQ(s.spec.roles.pilot_id, 1);
  ASSERT_EQ(s.spec.roles.successor_ids, std::vector<int>{2});
  AgentBrain b = s.make(2);
  ASSERT_EQ(b.configuredRole(), Role::Virtual);
  const int64_t last = 100;  // the pilot's parameters stop after tick 100
  const int64_t took = firstPilotTick(s, b, 0, 400, last);
  const auto lost_ticks = static_cast<int64_t>(std::lround(s.spec.timing.pilot_lost_s / s.dt()));
  EXPECT_GE(took, last + lost_ticks) << "took over before pilot_lost_s";
  EXPECT_LE(took, last + lost_ticks + 1) << "took over later than one tick after pilot_lost_s";
}

TEST(BrainSuccession, ASuccessorDoesNotTakeOverWhileThePilotSpeaks) {
  const Paper s;
  AgentBrain b = s.make(2);
  for (int64_t k = 0; k < 300; ++k) {
    b.step(inputsAt(s, k, k));
    ASSERT_EQ(b.actingRole(), Role::Virtual) << "tick " << k;
  }
}

TEST(BrainSuccession, ALowerRankedSuccessorWaitsForItsRank) {
  Paper s;
  s.spec.roles.successor_ids = {2, 3};
  AgentBrain second = s.make(3);
  const int64_t last = 100;
  const auto lost_ticks = static_cast<int64_t>(std::lround(s.spec.timing.pilot_lost_s / s.dt()));
  // Nobody else speaks: rank 2 waits twice pilot_lost_s.
  const int64_t took = firstPilotTick(s, second, 0, 400, last);
  EXPECT_GE(took, last + 2 * lost_ticks);
  EXPECT_LE(took, last + 2 * lost_ticks + 1);
}

TEST(BrainSuccession, ALowerRankedSuccessorDoesNotRaceTheFirst) {
  Paper s;
  s.spec.roles.successor_ids = {2, 3};
  AgentBrain first = s.make(2), second = s.make(3);
  const int64_t last = 100;
  // As over the bus: each hears the newest parameters of the tick before.
  AffineInput newest;
  for (int64_t k = 0; k < 500; ++k) {
    Inputs in = inputsAt(s, k, std::min(k, last));
    if (newest.valid) in.affine = newest;
    const Outputs o1 = first.step(in);
    second.step(in);
    ASSERT_NE(second.actingRole(), Role::Pilot) << "tick " << k << ": rank 2 raced rank 1";
    if (o1.has_affine) {
      newest.valid = true;
      newest.source_id = 2;
      newest.tick = k;
      newest.t_s = in.t_s;
      newest.s = o1.affine;
    }
  }
  EXPECT_EQ(first.actingRole(), Role::Pilot);
}

// --- Stale and rejoining neighbours -----------------------------------------

/// A follower with every neighbour at its target, fresh, and itself at its target.
Inputs followerInputs(const Paper& s, const AgentBrain& b, int64_t k) {
  Inputs in = inputsAt(s, k, k);
  in.own.valid = true;
  in.own.tick = k;
  in.own.airborne = true;
  in.own.state.p_W = s.target(b.id(), in.affine.s);
  for (int j : b.neighbourIds()) {
    NeighbourPose n;
    n.id = j;
    n.fresh = true;
    n.tick = k - 1;
    n.p_W = s.target(j, in.affine.s);
    in.neighbours.push_back(n);
  }
  return in;
}

constexpr int kFollower = 4;

/// The neighbour of kFollower whose pose the tests move.
int movedNeighbour(const AgentBrain& b) { return b.neighbourIds().back(); }

NeighbourPose& poseOf(Inputs& in, int id) {
  for (NeighbourPose& n : in.neighbours)
    if (n.id == id) return n;
  throw std::logic_error("not a neighbour");
}

TEST(BrainNeighbours, AllFreshAtTheirTargetsIsNotDegraded) {
  const Paper s;
  AgentBrain b = s.make(kFollower);
  ASSERT_EQ(b.configuredRole(), Role::Follower);
  ASSERT_FALSE(b.neighbourIds().empty());
  const Outputs o = b.step(followerInputs(s, b, 10));
  EXPECT_TRUE(o.has_command);
  EXPECT_FALSE(o.degraded);
}

TEST(BrainNeighbours, AStaleNeighbourIsNotUsedAndMarksDegraded) {
  const Paper s;
  AgentBrain at_target = s.make(kFollower), stale = s.make(kFollower), fresh_off = s.make(kFollower);
  const int j = movedNeighbour(at_target);
  const Eigen::Vector3d off(3.0, -2.0, 0.0);

  const Outputs o_ref = at_target.step(followerInputs(s, at_target, 10));
  Inputs in = followerInputs(s, stale, 10);
  poseOf(in, j).p_W += off;
  poseOf(in, j).fresh = false;
  const Outputs o_stale = stale.step(in);
  poseOf(in, j).fresh = true;
  const Outputs o_fresh = fresh_off.step(in);

  EXPECT_TRUE(o_stale.degraded);
  EXPECT_FALSE(o_fresh.degraded);
  // Stale: its target stands in, so the command is the one with it at its target.
  EXPECT_LT((o_stale.v_des_W - o_ref.v_des_W).norm(), 1e-12);
  // Fresh 3.6 m off: it is used, and pulls the follower (by a few cm/s on
  // the first tick: Theorem 3's relaxed sweep starts from the own velocity).
  EXPECT_GT((o_fresh.v_des_W - o_ref.v_des_W).norm(), 0.01);
}

/// One follower brain through: fresh at target, stale (if `silent`), then
/// fresh at `back_off` from its target; returns the last outputs.
struct Rejoin {
  Outputs at_return;
  Outputs later;  // one tick on, at `later_off`
};
Rejoin rejoin(const Paper& s, bool silent, const Eigen::Vector3d& back_off, const Eigen::Vector3d& later_off) {
  AgentBrain b = s.make(kFollower);
  const int j = movedNeighbour(b);
  b.step(followerInputs(s, b, 10));
  Inputs in = followerInputs(s, b, 11);
  if (silent) poseOf(in, j).fresh = false;
  b.step(in);
  in = followerInputs(s, b, 12);
  poseOf(in, j).p_W += back_off;
  Rejoin r;
  r.at_return = b.step(in);
  in = followerInputs(s, b, 13);
  poseOf(in, j).p_W += later_off;
  r.later = b.step(in);
  return r;
}

TEST(BrainNeighbours, AReturningNeighbourFarFromItsTargetIsNotUsed) {
  const Paper s;
  const Eigen::Vector3d far(2.0, 0.0, 0.0), none = Eigen::Vector3d::Zero();
  const Rejoin back_far = rejoin(s, true, far, none);
  const Rejoin back_at_target = rejoin(s, true, none, none);
  EXPECT_TRUE(back_far.at_return.degraded);
  EXPECT_LT((back_far.at_return.v_des_W - back_at_target.at_return.v_des_W).norm(), 1e-12)
      << "a rejoining neighbour 2 m out of place must not pull";
  // The same pose from a neighbour that never went silent is used.
  const Rejoin never_silent = rejoin(s, false, far, none);
  EXPECT_FALSE(never_silent.at_return.degraded);
  EXPECT_GT((never_silent.at_return.v_des_W - back_at_target.at_return.v_des_W).norm(), 0.01);
}

TEST(BrainNeighbours, AReturningNeighbourIsUsedOnceWithinTheRejoinTolerance) {
  const Paper s;
  // 0.6 m out: still not used; 0.4 m out: used (kRejoinTolerance_m = 0.5).
  EXPECT_TRUE(rejoin(s, true, Eigen::Vector3d(0.6, 0, 0), Eigen::Vector3d(0.6, 0, 0)).later.degraded);
  const Rejoin near = rejoin(s, true, Eigen::Vector3d(0.4, 0, 0), Eigen::Vector3d(2.0, 0, 0));
  EXPECT_FALSE(near.at_return.degraded);
  // Once rejoined it is trusted again wherever it reports itself.
  EXPECT_FALSE(near.later.degraded);
}

// --- Closed loop: the age at which a silent neighbour counts as stale ------

TEST(BrainNeighbours, InProcessANeighbourGoesStaleAfterNeighbourStaleSeconds) {
  const scenario::ScenarioSpec spec = loadPaper();
  InProcessSwarm swarm(spec);
  const formation::StressDesign stress = formation::designStress(spec.formation);
  const std::vector<int> nbrs = stress.neighbours(kFollower);
  ASSERT_FALSE(nbrs.empty());
  int watcher = 0;  // a follower neighbour of the stopped agent: it reads its poses
  for (int j : nbrs)
    if (spec.roleOf(j) == Role::Follower) watcher = j;
  ASSERT_NE(watcher, 0);
  const double dt = spec.timing.dt_control_s;
  const auto stop_tick = static_cast<int64_t>(std::lround(6.0 / dt));
  int64_t first_degraded = -1;
  for (int64_t k = 0; k < stop_tick + 100; ++k) {
    if (k == stop_tick) swarm.stopAgent(kFollower);
    swarm.step();
    if (k > stop_tick - 50 && k < stop_tick) ASSERT_FALSE(swarm.outputs(watcher).degraded) << "tick " << k;
    if (k >= stop_tick && first_degraded < 0 && swarm.outputs(watcher).degraded) first_degraded = k;
  }
  const auto stale_ticks = static_cast<int64_t>(std::lround(spec.timing.neighbour_stale_s / dt));
  // Its last pose is from tick stop_tick - 1; stale once older than neighbour_stale_s.
  EXPECT_GE(first_degraded, stop_tick - 1 + stale_ticks);
  EXPECT_LE(first_degraded, stop_tick + stale_ticks + 1);
}


TEST(BrainSuccession, APilotThatRestartsWhileASuccessorFliesJoinsAsALeader) {
  const Paper s;
  AgentBrain restarted = s.make(1);
  Inputs in = followerInputs(s, restarted, 500);
  in.affine.source_id = 2;  // the successor's parameters are on the bus
  const Outputs o = restarted.step(in);
  EXPECT_EQ(restarted.actingRole(), Role::Leader) << "it must not split the formation";
  EXPECT_FALSE(o.has_affine);
  EXPECT_TRUE(o.has_command);
  // At a normal start (nobody else flies the formation) it is the pilot.
  AgentBrain fresh = s.make(1);
  Inputs start = followerInputs(s, fresh, 0);
  start.affine.valid = false;
  EXPECT_TRUE(fresh.step(start).has_affine);
  EXPECT_EQ(fresh.actingRole(), Role::Pilot);
}

// --- Failsafe: no own state, no command -------------------------------------

TEST(BrainFailsafe, APhysicalAgentWithoutItsStateSendsNoCommand) {
  // The simulator's failsafe (hover, then land) takes over a drone whose
  // agent stops commanding; the brain must not command from a state it lacks.
  const Paper s;
  for (int id : {1, kFollower}) {
    AgentBrain b = s.make(id);
    Inputs in = followerInputs(s, b, 10);
    in.own.valid = false;
    const Outputs blind = b.step(in);
    EXPECT_FALSE(blind.has_command) << "agent " << id;
    in = followerInputs(s, b, 11);
    EXPECT_TRUE(b.step(in).has_command) << "agent " << id << " once its state is back";
  }
}

TEST(BrainFailsafe, AVirtualLeaderWithoutParametersHoldsTheLastAndIsDegraded) {
  const Paper s;
  AgentBrain b = s.make(3);
  const Outputs with = b.step(inputsAt(s, 10, 10));
  Inputs in = inputsAt(s, 11, 10);
  in.affine.valid = false;
  const Outputs without = b.step(in);
  EXPECT_FALSE(with.degraded);
  EXPECT_TRUE(without.degraded);
  EXPECT_LT((without.p_W - with.p_W).norm(), 1e-12) << "it stays where the last parameters put it";
  EXPECT_LT((with.p_W - s.target(3, s.affine(0.0))).norm(), 1e-12);
}

// --- Closed loop: the pilot killed in flight --------------------------------

TEST(BrainSuccession, InProcessTheSuccessorFliesTheFormationOnWhenThePilotIsKilled) {
  const scenario::ScenarioSpec spec = loadPaper();
  InProcessSwarm swarm(spec);
  const double dt = spec.timing.dt_control_s;
  const auto stop_tick = static_cast<int64_t>(std::lround(10.0 / dt));  // cruising
  const auto end_tick = static_cast<int64_t>(std::lround(16.0 / dt));
  const int successor = spec.roles.successor_ids.front();
  int64_t took = -1;
  int collisions = 0;
  double peak_error_m = 0, worst_error_m = 0, x_at_stop = 0;
  const auto recover_ticks = static_cast<int64_t>(std::lround(4.0 / dt));
  for (int64_t k = 0; k < end_tick; ++k) {
    if (k == stop_tick) {
      swarm.stopAgent(spec.roles.pilot_id);
      x_at_stop = swarm.position(kFollower).x();
    }
    const SwarmSample s = swarm.step();
    collisions += s.collisions;
    if (k < stop_tick) ASSERT_FALSE(swarm.outputs(successor).has_affine) << "tick " << k;
    if (took < 0 && swarm.outputs(successor).has_affine) took = k;
    if (took >= 0) peak_error_m = std::max(peak_error_m, s.formation_error_m);
    if (took >= 0 && k >= took + recover_ticks) worst_error_m = std::max(worst_error_m, s.formation_error_m);
  }
  const auto lost_ticks = static_cast<int64_t>(std::lround(spec.timing.pilot_lost_s / dt));
  EXPECT_GE(took, stop_tick + lost_ticks - 1);
  EXPECT_LE(took, stop_tick + lost_ticks + 2);
  EXPECT_EQ(collisions, 0);
  // The takeover is a transient (the parameters froze while the pilot was
  // silent, and the successor resumes the route from rest: the followers
  // brake from 2 m/s cruise on their own gains, 3.1 m stacked over the four;
  // ~2 m while the neighbours fed forward each other's robust terms, which
  // acted as a stiff common-mode gain: README, departure 1), then the
  // formation is held again within 4 s.
  EXPECT_LT(peak_error_m, 3.5);
  EXPECT_LT(worst_error_m, 0.4) << "formation error from 4 s after the takeover";
  EXPECT_GT(swarm.position(kFollower).x() - x_at_stop, 5.0) << "the formation flew on along the route";
}

}  // namespace
}  // namespace swarm::autonomy
