#include "autonomy/brain.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "autonomy/mission.hpp"
#include "formation/safety_filter.hpp"
#include "dynamics/outer_loop.hpp"
#include "world/world.hpp"
#include "world/world_spec.hpp"
#include "formation/command_limits.hpp"

namespace swarm::autonomy {
namespace {

using scenario::Role;

// How far the affine parameters are extrapolated from the message time: far
// enough to cover a tick or two of transport, not so far that a lost pilot
// drags the formation along.
constexpr double kMaxExtrapolation_s = 0.1;
// Below this height horizontal commands are faded in, so a drone on the
// ground climbs straight up before it moves.
constexpr double kGroundFade_m = 0.4;
// A drone counts as blocked when the safety cap leaves less than this
// fraction of a command of at least kBlockedMinSpeed; it then slides along
// the obstacle at up to kSlideSpeed.
constexpr double kBlockedFraction = 0.3;
// A neighbour that went silent (stale) and speaks again is used only once it
// is back within this distance of its affine target; until then its target
// stands in, as while it was silent. Why: a restarted or reconnected agent
// starts where its drone was left (hovering or landed, metres behind), and
// the stress law would drag its neighbours back towards it, head-on into it.
// It flies back to its place on its own; relative sensing still avoids it.
constexpr double kRejoinTolerance_m = 0.5;
constexpr double kBlockedMinSpeed_mps = 0.3;
// Obstacle points within this height of the pilot count for the shape
// planner (a 2D formation flies at one altitude).
constexpr double kPlannerSliceHalf_m = 0.3;
constexpr double kSlideSpeed_mps = 1.0;
// A 2D formation: a failed drone counts as an obstacle only while it is
// within this height of the drone (one that has landed below is passed over).
constexpr double kFailedObstacleHeight_m = 1.0;

formation::AffineState extrapolate(const formation::AffineState& s, double tau) {
  tau = std::clamp(tau, 0.0, kMaxExtrapolation_s);
  formation::AffineState o = s;
  o.A = s.A + s.A_dot * tau + 0.5 * s.A_ddot * tau * tau;
  o.A_dot = s.A_dot + s.A_ddot * tau;
  o.b = s.b + s.b_dot * tau + 0.5 * s.b_ddot * tau * tau;
  o.b_dot = s.b_dot + s.b_ddot * tau;
  return o;
}

// The relaxation that makes one Jacobi sweep per tick of Theorem 3 contract
// with margin: 1.8 / mu_max, capped at 1 (the plain law when it already does).
double autoRelaxation(const formation::StressDesign& d) {
  const int nf = static_cast<int>(d.follower_ids.size());
  if (nf == 0) return 1.0;
  Eigen::MatrixXd s(nf, nf);
  for (int a = 0; a < nf; ++a)
    for (int b = 0; b < nf; ++b) s(a, b) = d.omega(d.follower_ids[a] - 1, d.follower_ids[b] - 1);
  const Eigen::VectorXd inv_sqrt = s.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd m = inv_sqrt.asDiagonal() * s * inv_sqrt.asDiagonal();
  const double mu_max = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  return std::min(1.0, 1.8 / mu_max);
}

}  // namespace

struct AgentBrain::Impl {
  scenario::ScenarioSpec spec;  // a copy: the brain outlives no one but owns its config
  formation::StressDesign stress;
  dynamics::Airframe airframe;
  int id;
  Role configured;
  Role acting;
  int dim;
  Eigen::Vector3d r_i, r_pilot;
  std::vector<int> neighbour_ids;
  std::vector<int> affine_sources;
  int successor_rank = 0;  // 1-based rank among successors, 0 if not one
  std::unique_ptr<formation::FollowerController> follower;
  std::unique_ptr<formation::LeaderController> leader;
  std::unique_ptr<formation::AvoidanceTerms> avoidance;
  std::unique_ptr<formation::ShapePlanner> planner;  // acting pilot: A(t) and route offset from the environment
  std::vector<formation::ObstaclePoint> seen_scratch, clear_scratch;
  MissionPath mission;
  bool took_over = false;
  bool first_step = true;
  Eigen::Vector3d hold_p_W = Eigen::Vector3d::Zero();  // pilot: take-off hold point
  Eigen::Vector3d virtual_p_W = Eigen::Vector3d::Zero();  // virtual acting pilot's own position
  bool virtual_p_valid = false;
  formation::AffineState last_affine;
  bool have_last_affine = false;
  std::vector<formation::NeighbourState> nbr_scratch;
  // Theorem 3's Jacobi sweep: v <- v + relaxation (F(v) - v) contracts iff
  // relaxation * mu_max < 2, mu the eigenvalues of Gamma_f^-1 Omega_ff (real,
  // positive: similar to Gamma^-1/2 Omega_ff Gamma^-1/2). 1 is the paper's law.
  double relaxation = 1.0;
  Eigen::Vector3d v_prev_cmd = Eigen::Vector3d::Zero();
  bool has_v_prev = false;
  std::vector<formation::LeaderNeighbourState> leader_scratch;
  std::vector<formation::NearbyDrone> nearby_scratch;
  std::vector<Eigen::Vector3d> failed_scratch;  // closest body points of failed drones seen

  /// A drone seen nearby that is a neighbour whose poses have stopped (its
  /// agent died or lost the bus: its drone is in failsafe). A neighbour not
  /// yet heard from (tick < 0, at start) is not failed.
  bool failedNeighbour(const Inputs& in, const SeenDrone& d) const {
    if (dim == 2 && std::abs(d.p_W.z() - in.own.state.p_W.z()) > kFailedObstacleHeight_m) return false;
    for (const NeighbourPose& nb : in.neighbours)
      if (nb.id == d.id) return !nb.fresh && nb.tick >= 0;
    return false;
  }
  std::map<int, bool> neighbour_was_fresh, neighbour_rejoining;  // see kRejoinTolerance_m

  /// Whether neighbour `n` (whose affine target is p_star_W) is used as it
  /// reports itself: fresh, and not rejoining from far out of place.
  bool trusted(const NeighbourPose& n, const Eigen::Vector3d& p_star_W) {
    bool& was_fresh = neighbour_was_fresh[n.id];
    bool& rejoining = neighbour_rejoining[n.id];
    if (!n.fresh) {
      rejoining = rejoining || was_fresh;  // never heard of yet (start-up): not a rejoin
      return false;
    }
    was_fresh = true;
    if (rejoining && formation::maskToDimension(n.p_W - p_star_W, dim).norm() > kRejoinTolerance_m) return false;
    rejoining = false;
    return true;
  }

  Impl(const scenario::ScenarioSpec& s, const formation::StressDesign& st, const dynamics::Airframe& af, int agent_id)
      : spec(s), stress(st), airframe(af), id(agent_id) {
    if (id < 1 || id > spec.numAgents()) throw std::invalid_argument("agent id not in the formation");
    configured = spec.roleOf(id);
    acting = configured;
    dim = spec.formation.dimension;
    r_i = spec.formation.nominal[static_cast<size_t>(id - 1)];
    r_pilot = spec.formation.nominal[static_cast<size_t>(spec.roles.pilot_id - 1)];
    affine_sources.push_back(spec.roles.pilot_id);
    for (size_t k = 0; k < spec.roles.successor_ids.size(); ++k) {
      affine_sources.push_back(spec.roles.successor_ids[k]);
      if (spec.roles.successor_ids[k] == id) successor_rank = static_cast<int>(k) + 1;
    }
    if (configured == Role::Follower) {
      neighbour_ids = stress.neighbours(id);
      follower = std::make_unique<formation::FollowerController>(spec.control.follower, dim, stress.gamma(id));
      relaxation = spec.control.theorem3_relaxation > 0 ? spec.control.theorem3_relaxation
                                                          : autoRelaxation(stress);
    } else if (configured == Role::Leader || configured == Role::Pilot) {
      // A physical leader tracks its target relative to its leader neighbours;
      // the pilot keeps a leader controller for when it rejoins as a leader.
      for (int j : stress.leaderNeighbours(id))
        if (spec.isPhysical(j) || j == spec.roles.pilot_id) neighbour_ids.push_back(j);
      formation::LeaderGains lg;
      lg.k_formation = spec.control.leader_gain;
      lg.max_speed_mps = spec.control.follower.max_speed_mps;
      lg.max_accel_mps2 = spec.control.follower.max_accel_mps2;
      leader = std::make_unique<formation::LeaderController>(lg, dim);
    }
    if (spec.isPhysical(id)) {
      formation::AvoidanceGains ag = spec.control.avoidance;
      ag.beams_per_revolution = spec.sensor.pattern == world::SensorSpec::Pattern::Ring ? spec.sensor.beams : 0;
      avoidance = std::make_unique<formation::AvoidanceTerms>(ag, dim, id);
    }
    if (spec.control.planner.enabled && (configured == Role::Pilot || successor_rank > 0)) makePlanner();
    mission = MissionPath(spec.mission.waypoints, spec.mission.cruise_speed_mps, spec.mission.waypoint_radius_m,
                          spec.control.pilot.position_gain, dim, spec.mission.cruise_accel_mps2);
    hold_p_W = spec.start_positions[static_cast<size_t>(id - 1)];
  }

  void makePlanner() {
    std::vector<bool> physical;
    for (int k = 1; k <= spec.numAgents(); ++k) physical.push_back(spec.isPhysical(k));
    planner = std::make_unique<formation::ShapePlanner>(spec.control.planner, spec.formation.nominal, physical,
                                                        spec.roles.pilot_id, airframe.body_radius_m);
    if (!spec.control.planner.known_map) return;
    // Known obstacles: the map's surface at the flight altitude.
    const world::World map = world::World::build(world::loadWorldFile(spec.world_path));
    std::vector<formation::ObstaclePoint> known;
    for (const Eigen::Vector3d& c : map.surfaceVoxelCenters())
      if (std::abs(c.z() - spec.mission.altitude_m) <= kPlannerSliceHalf_m) known.push_back(c.head<2>());
    planner->addKnownPoints(known);
  }

  double altitudeOf(const Eigen::Vector3d& r) const { return dim == 2 ? spec.mission.altitude_m : spec.mission.altitude_m + r.z(); }

  /// The shape part of the mission at t (A and its derivatives), b zero.
  formation::AffineState shapeAt(double t) const {
    formation::AffineState s = spec.mission.shape.evaluate(t);
    s.b.setZero();
    s.b_dot.setZero();
    s.b_ddot.setZero();
    return s;
  }

  /// The formation's parameters at t from the latest message, or from the
  /// pilot's start before the pilot has said anything.
  formation::AffineState affineAt(const Inputs& in) const {
    if (in.affine.valid) return extrapolate(in.affine.s, in.t_s - in.affine.t_s);
    if (have_last_affine) return last_affine;
    Eigen::Vector3d p0 = spec.start_positions[static_cast<size_t>(spec.roles.pilot_id - 1)];
    p0.z() = altitudeOf(r_pilot);
    formation::AffineState s = shapeAt(in.t_s);
    s.b = p0 - s.A * r_pilot;
    if (dim == 2) s.b.z() = spec.mission.altitude_m;
    return s;
  }

  /// Velocity or acceleration command -> thrust + attitude setpoint.
  void vehicleCommand(const Inputs& in, const Eigen::Vector3d& v_cmd, const Eigen::Vector3d& a_cmd, bool accel_law,
                      double z_ref, double vz_ref, Outputs& out) {
    const dynamics::VehicleState& s = in.own.state;
    const scenario::VehicleGains& g = spec.control.vehicle;
    Eigen::Vector3d a_des;
    if (accel_law) {
      a_des = a_cmd;
    } else {
      a_des = a_cmd + g.velocity_gain * (v_cmd - s.v_W);
    }
    if (dim == 2) {
      a_des.z() = g.altitude_gain * (z_ref - s.p_W.z()) + g.altitude_damping * (vz_ref - s.v_W.z());
    }
    // Horizontal limit, and a straight climb out of ground effect first.
    Eigen::Vector3d horiz(a_des.x(), a_des.y(), 0.0);
    horiz = formation::clampNorm(horiz, g.max_accel_mps2);
    const double fade = std::clamp((s.p_W.z() - 0.1) / kGroundFade_m, 0.0, 1.0);
    a_des.x() = horiz.x() * fade;
    a_des.y() = horiz.y() * fade;
    out.a_des_W = a_des;
    out.v_des_W = v_cmd;
    out.setpoint = dynamics::accelerationToSetpoint(a_des, dynamics::YawSetpoint{g.yaw_rad, 0.0}, s, airframe);
    out.has_command = true;
    out.command_mode = 1;
  }

  Eigen::Vector3d avoidTerm(const Inputs& in, const formation::AffineState& aff, Outputs& out) {
    if (!avoidance || !in.own.valid) return Eigen::Vector3d::Zero();
    nearby_scratch.clear();
    failed_scratch.clear();
    const int wing_i = spec.formation.wing[static_cast<size_t>(id - 1)];
    for (const SeenDrone& d : in.nearby) {
      if (d.id < 1 || d.id > spec.numAgents() || d.id == id) continue;
      if (failedNeighbour(in, d)) {
        // It no longer flies itself, so it does not take its half of the gap:
        // an obstacle, its closest body point what a range sensor would return.
        Eigen::Vector3d towards_me = formation::maskToDimension(in.own.state.p_W - d.p_W, dim);
        const double n = towards_me.norm();
        if (n > 1e-9) failed_scratch.push_back(d.p_W + towards_me / n * std::min(airframe.body_radius_m, n));
        continue;
      }
      formation::NearbyDrone n;
      n.id = d.id;
      n.p_W = d.p_W;
      n.v_W = d.v_W;
      const int wing_j = spec.formation.wing[static_cast<size_t>(d.id - 1)];
      n.same_wing = wing_i != 0 && wing_i == wing_j;
      const Eigen::Vector3d dr = aff.A * (r_i - spec.formation.nominal[static_cast<size_t>(d.id - 1)]);
      n.desired_distance_m = formation::maskToDimension(dr, dim).norm();
      nearby_scratch.push_back(n);
    }
    const auto o = avoidance->compute(in.own.state.p_W, in.own.state.v_W, in.hits, nearby_scratch, failed_scratch);
    out.avoiding = o.u_obstacle_W.squaredNorm() > 1e-12 || o.u_collision_W.squaredNorm() > 1e-12;
    out.reconfiguring = o.u_reconfiguration_W.norm() > kReconfigurationActive_mps;
    return o.u_total_W;
  }

  /// Acceleration feed-forward: the rate of change of the formation (or
  /// route) part of the velocity command, without the avoidance terms.
  Eigen::Vector3d formFeedForward(const Eigen::Vector3d& v_form, double dt_s) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (has_ff_prev && dt_s > 0) a = (v_form - ff_prev_v) / dt_s;
    ff_prev_v = v_form;
    has_ff_prev = true;
    // Smoothed over a few ticks: the law's velocity moves with the range
    // readings (avoidance) and the neighbours' one-tick-old inputs, and a
    // rate of them is jitter.
    ff_smoothed += spec.control.vehicle.feed_forward_smoothing * (formation::clampNorm(a, spec.control.vehicle.max_accel_mps2) - ff_smoothed);
    return ff_smoothed;
  }
  Eigen::Vector3d ff_prev_v = Eigen::Vector3d::Zero(), ff_smoothed = Eigen::Vector3d::Zero();
  bool has_ff_prev = false;
  bool capped = false;  // the last safeVelocity() cut the command: no feed-forward into the obstacle

  /// The safety cap on closing speed towards what the drone sees (call after
  /// avoidTerm(), which finds the obstacle points).
  Eigen::Vector3d safeVelocity(const Inputs& in, const Eigen::Vector3d& v_cmd, Outputs& out) {
    if (!avoidance || !in.own.valid) return v_cmd;
    const auto cap = [&](const Eigen::Vector3d& v) {
      return formation::limitApproach(in.own.state.p_W, v, avoidance->obstaclePoints(), nearby_scratch,
                                      airframe.body_radius_m, dim, spec.control.safety);
    };
    formation::SafetyResult r = cap(v_cmd);
    out.avoiding |= r.limited;
    capped = r.limited_by_obstacle;
    // Blocked head-on (the cap took most of a real command, as in front of a
    // wall whose far side holds the target): radial repulsion has a local
    // minimum there, so slide along the obstacle towards the side the
    // formation is passing on, the side of the formation's anchor (the
    // pilot) relative to the obstacle point.
    const double want = v_cmd.norm();
    const auto& points = avoidance->obstaclePoints();
    if (r.limited && want > kBlockedMinSpeed_mps && r.v_W.norm() < kBlockedFraction * want && !points.empty() && dim == 2) {
      const Eigen::Vector3d p = formation::maskToDimension(in.own.state.p_W, dim);
      const Eigen::Vector3d* nearest = &points.front();
      for (const Eigen::Vector3d& q : points)
        if ((p - q).squaredNorm() < (p - *nearest).squaredNorm()) nearest = &q;
      const Eigen::Vector3d n = (p - formation::maskToDimension(*nearest, dim)).normalized();
      Eigen::Vector3d t(-n.y(), n.x(), 0.0);
      const formation::AffineState a = affineAt(in);
      const Eigen::Vector3d anchor = formation::maskToDimension(a.A * r_pilot + a.b, dim);
      if (t.dot(anchor - p) < 0) t = -t;
      r = cap(v_cmd + std::min(want, kSlideSpeed_mps) * t);
    }
    return r.v_W;
  }
  /// What a follower's neighbours feed forward (Theorem 3's p_dot): the
  /// nominal part of its law, u_i without its robust term and without the
  /// avoidance and safety terms. With u_i = ubar_i - k sat(e_i/phi) and the
  /// neighbours feeding forward ubar_j, Omega_ff ubar_f = Omega_ff (p*_f' - alpha e_f),
  /// so each follower's error obeys e_i' = -alpha e_i + d_i - k sat(e_i/phi)
  /// plus its own avoidance: the paper's Lyapunov argument per drone. Feeding
  /// forward the whole u_j gives instead
  ///     e_f' = -alpha e_f + d_f - (Omega_ff^-1 Gamma) k sat(e_f/phi) + ...,
  /// and for the paper's matrix Omega_ff^-1 Gamma has eigenvalues up to 14.7 and
  /// a symmetric part that is not positive definite (-0.08): the robust terms,
  /// avoidance swerves and safety caps of each drone reach all others amplified,
  /// and under a 3 N wind the formation tore (README, "departs from the paper").
  Eigen::Vector3d sharedVelocity(const Eigen::Vector3d& v_law, const Eigen::Vector3d& robust) const {
    return formation::clampNorm(v_law - robust, spec.control.follower.max_speed_mps);
  }

  /// The same for an acceleration command: the velocity it reaches within
  /// the velocity loop's time constant must respect the cap.
  Eigen::Vector3d safeAcceleration(const Inputs& in, const Eigen::Vector3d& a_cmd, Outputs& out) {
    const double horizon_s = 1.0 / spec.control.vehicle.velocity_gain;
    const Eigen::Vector3d v_pred = in.own.state.v_W + a_cmd * horizon_s;
    const Eigen::Vector3d v_safe = safeVelocity(in, v_pred, out);
    return a_cmd + (v_safe - v_pred) / horizon_s;
  }

  /// The planner's shape and route offset for this tick (the scripted shape
  /// and no offset without a planner or before take-off).
  formation::ShapePlanner::Plan planFor(const Inputs& in, const Eigen::Vector3d& p_me, bool flying) {
    formation::ShapePlanner::Plan plan;
    plan.shape = shapeAt(in.t_s);
    if (!planner || !flying) return plan;
    seen_scratch.clear();
    for (const formation::RangeHit& h : in.hits)
      if (std::abs(h.point_W.z() - p_me.z()) <= kPlannerSliceHalf_m) seen_scratch.push_back(h.point_W.head<2>());
    clear_scratch.clear();
    for (const Eigen::Vector3d& e : in.clear_ends_W) clear_scratch.push_back(e.head<2>());
    const auto [from, to] = mission.segment();
    return planner->update(plan.shape, p_me, from, to, seen_scratch, clear_scratch, in.dt_s);
  }

  void stepPilot(const Inputs& in, Outputs& out) {
    Eigen::Vector3d p_me, v_me;
    const bool physical = spec.isPhysical(id);
    if (physical) {
      if (!in.own.valid) return;
      p_me = in.own.state.p_W;
      v_me = in.own.state.v_W;
    } else {
      if (!virtual_p_valid) {
        const formation::AffineState a = affineAt(in);
        virtual_p_W = a.A * r_i + a.b;
        virtual_p_valid = true;
      }
      p_me = virtual_p_W;
      v_me = Eigen::Vector3d::Zero();
    }
    const bool flying = took_over || in.t_s >= spec.mission.takeoff_s;
    const formation::ShapePlanner::Plan plan = planFor(in, p_me, flying);
    const formation::AffineState& shape = plan.shape;
    // The route is the pilot slot's; a successor flies it offset by its own slot.
    const Eigen::Vector3d slot_offset = shape.A * (r_pilot - r_i);
    Eigen::Vector3d v_cmd;
    if (!flying) {
      v_cmd = spec.control.pilot.hold_gain * (hold_p_W - p_me);
    } else {
      // The planned offset moves the route's line sideways: fly along the
      // shifted line, and onto it at the planned rate.
      const auto [from, to] = mission.segment();
      Eigen::Vector3d n_route(-(to - from).y(), (to - from).x(), 0.0);
      n_route = n_route.norm() > 1e-9 ? Eigen::Vector3d(n_route.normalized()) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d p_slot = p_me + slot_offset;
      v_cmd = mission.velocity(p_slot - plan.offset_m * n_route, in.dt_s);
      if (planner) {
        const double c_me = (p_slot - to).dot(n_route);
        v_cmd += n_route * (plan.offset_rate_mps + spec.control.planner.cross_track_gain_per_s * (plan.offset_m - c_me));
      }
    }
    v_cmd = formation::maskToDimension(v_cmd, dim);
    if (dim == 2) v_cmd.z() = 0;
    Eigen::Vector3d a_ff = formFeedForward(v_cmd, in.dt_s);
    if (physical) v_cmd += avoidTerm(in, shape, out);
    v_cmd = formation::clampNorm(v_cmd, spec.control.follower.max_speed_mps);
    if (physical) v_cmd = safeVelocity(in, v_cmd, out);
    if (physical && capped) a_ff.setZero();
    if (physical) {
      vehicleCommand(in, v_cmd, a_ff, false, altitudeOf(r_i), 0.0, out);
      out.p_W = p_me;
      out.v_W = v_me;
      out.v_cmd_W = v_cmd;
      out.a_W = out.a_des_W;
    } else {
      // A virtual acting pilot moves exactly as commanded (it has no body).
      virtual_p_W += v_cmd * in.dt_s;
      if (dim == 2) virtual_p_W.z() = spec.mission.altitude_m;
      p_me = virtual_p_W;
      v_me = v_cmd;
      out.p_W = p_me;
      out.v_W = v_me;
      out.v_cmd_W = v_me;
      out.a_W.setZero();
    }
    Eigen::Vector3d p_anchor = p_me;
    if (dim == 2) p_anchor.z() = spec.mission.altitude_m;
    out.affine = formation::withPilot(shape, p_anchor, formation::maskToDimension(v_me, dim),
                                      formation::maskToDimension(out.a_W, dim), r_i);
    if (dim == 2) {
      out.affine.b.z() = spec.mission.altitude_m;
      out.affine.b_dot.z() = 0;
      out.affine.b_ddot.z() = 0;
    }
    out.has_affine = true;
  }

  void stepVirtual(const Inputs& in, Outputs& out) {
    const formation::AffineState a = affineAt(in);
    const formation::TargetState t = formation::affineTarget(a, r_i);
    out.p_W = t.p_W;
    out.v_W = t.v_W;
    out.v_cmd_W = t.v_W;
    out.a_W = t.a_W;
    out.degraded = !in.affine.valid;
  }

  void stepLeader(const Inputs& in, Outputs& out) {
    if (!in.own.valid) return;
    const formation::AffineState a = affineAt(in);
    const formation::TargetState target = formation::affineTarget(a, r_i);
    leader_scratch.clear();
    for (const NeighbourPose& n : in.neighbours) {
      formation::LeaderNeighbourState l;
      l.id = n.id;
      const Eigen::Vector3d r_j = spec.formation.nominal[static_cast<size_t>(n.id - 1)];
      l.p_star_W = a.A * r_j + a.b;
      const bool use = trusted(n, l.p_star_W);
      l.p_W = use ? n.p_W : l.p_star_W;
      leader_scratch.push_back(l);
      out.degraded |= !use;
    }
    if (leader_scratch.empty()) {
      // No leader neighbour: track the target relative to the formation's
      // anchor (the pilot), a neighbour that is always where it should be.
      formation::LeaderNeighbourState anchor;
      anchor.id = spec.roles.pilot_id;
      anchor.p_W = anchor.p_star_W = a.A * r_pilot + a.b;
      leader_scratch.push_back(anchor);
    }
    formation::ControlOutput c = leader->update(in.own.state.p_W, in.own.state.v_W, leader_scratch, target, in.dt_s);
    Eigen::Vector3d a_ff = formFeedForward(c.v_cmd_W, in.dt_s);
    Eigen::Vector3d v_cmd = c.v_cmd_W + avoidTerm(in, a, out);
    v_cmd = safeVelocity(in, formation::clampNorm(v_cmd, spec.control.follower.max_speed_mps), out);
    if (capped) a_ff.setZero();
    vehicleCommand(in, v_cmd, a_ff, false, altitudeOf(r_i), 0.0, out);
    out.p_W = in.own.state.p_W;
    out.v_W = in.own.state.v_W;
    out.v_cmd_W = v_cmd;
    out.a_W = out.a_des_W;
    out.degraded |= !in.affine.valid;
  }

  void stepFollower(const Inputs& in, Outputs& out) {
    if (!in.own.valid) return;
    const formation::AffineState a = affineAt(in);
    const formation::TargetState target = formation::affineTarget(a, r_i);
    nbr_scratch.clear();
    const bool theorem3 = spec.control.follower.law == formation::FollowerLaw::Theorem3;
    for (const NeighbourPose& n : in.neighbours) {
      formation::NeighbourState ns;
      ns.id = n.id;
      ns.weight = stress.weight(id, n.id);
      const formation::TargetState tj = formation::affineTarget(a, spec.formation.nominal[static_cast<size_t>(n.id - 1)]);
      if (trusted(n, tj.p_W)) {
        // Bring the pose to this tick: it was computed `age` ago (one tick in
        // lockstep, transport latency in real time).
        const double age_s = std::clamp((in.tick - n.tick) * spec.timing.dt_control_s, 0.0, kMaxExtrapolation_s);
        ns.p_W = n.p_W + n.v_cmd_W * age_s;
        // Theorem 3 feeds forward the neighbours' p_dot: in the paper's
        // single-integrator model that is their command u_j. Feeding their
        // measured velocity instead closes a loop through every neighbour's
        // velocity controller and oscillates on a real vehicle. The
        // double integrator damps on the measured velocities.
        ns.v_W = theorem3 ? n.v_cmd_W : n.v_W;
        ns.a_W = n.a_W;
      } else {
        // A stale (or rejoining) neighbour stands at its affine target: the
        // formation holds around a lost agent instead of chasing its last
        // known position.
        ns.p_W = tj.p_W;
        ns.v_W = tj.v_W;
        ns.a_W = tj.a_W;
        out.degraded = true;
      }
      nbr_scratch.push_back(ns);
    }
    formation::FollowerExtras extras;
    extras.v_star_W = target.v_W;
    const bool accel = spec.control.follower.law == formation::FollowerLaw::DoubleIntegrator;
    const Eigen::Vector3d u_avoid = avoidTerm(in, a, out);
    // The acceleration law takes the avoidance terms as accelerations. The
    // velocity laws get them added after the law, so the law's acceleration
    // feed-forward (the rate of its own command) never differentiates range
    // readings: 1 cm of sensor noise at 0.8 m would be ~2 m/s^2 of jitter.
    if (accel) extras.u_avoid_W = u_avoid;
    formation::ControlOutput c =
        follower->update(in.own.state.p_W, in.own.state.v_W, nbr_scratch,
                         in.affine.valid || have_last_affine ? target.p_W : in.own.state.p_W, in.dt_s, extras);
    Eigen::Vector3d v_shared = Eigen::Vector3d::Zero();  // what neighbours feed forward (sharedVelocity)
    if (accel) {
      c.a_cmd_W = safeAcceleration(in, c.a_cmd_W, out);
    } else {
      Eigen::Vector3d v_form = c.v_cmd_W;
      if (theorem3) {
        // Theorem 3 is implicit (each u_i uses the neighbours' u_j): every
        // tick is one sweep of a Jacobi iteration on it, relaxed so that it
        // contracts (see `relaxation`).
        if (!has_v_prev) v_prev_cmd = in.own.state.v_W;
        v_form = v_prev_cmd + relaxation * (v_form - v_prev_cmd);
        v_prev_cmd = v_form;
        has_v_prev = true;
      }
      c.a_cmd_W = formFeedForward(v_form, in.dt_s);
      c.v_cmd_W = safeVelocity(in, formation::clampNorm(v_form + u_avoid, spec.control.follower.max_speed_mps), out);
      if (capped) c.a_cmd_W.setZero();
      v_shared = sharedVelocity(v_form, c.robust_W);
    }
    vehicleCommand(in, c.v_cmd_W, c.a_cmd_W, accel, altitudeOf(r_i), 0.0, out);
    out.p_W = in.own.state.p_W;
    out.v_W = in.own.state.v_W;
    out.v_cmd_W = accel ? in.own.state.v_W : v_shared;
    out.a_W = out.a_des_W;
    out.degraded |= !in.affine.valid;
  }

  /// A successor takes the pilot role when the formation's parameters have
  /// been silent for pilot_lost_s times its rank (so successors do not race).
  void maybeTakeOver(const Inputs& in) {
    if (took_over || successor_rank == 0 || !have_last_affine) return;
    const double silent_s = in.t_s - last_affine_t_s;
    if (silent_s > spec.timing.pilot_lost_s * successor_rank) {
      took_over = true;
      acting = Role::Pilot;
      const formation::AffineState a = last_affine;
      virtual_p_W = a.A * r_i + a.b;
      virtual_p_valid = true;
      const Eigen::Vector3d p_me = spec.isPhysical(id) && in.own.valid ? in.own.state.p_W : virtual_p_W;
      mission.resumeFrom(p_me + shapeAt(in.t_s).A * (r_pilot - r_i));
    }
  }
  double last_affine_t_s = 0;

  Outputs step(const Inputs& in) {
    Outputs out;
    if (in.affine.valid && in.affine.source_id != id) {
      last_affine = extrapolate(in.affine.s, in.t_s - in.affine.t_s);
      have_last_affine = true;
      last_affine_t_s = in.affine.t_s;
    }
    // A pilot that (re)starts while another leader already flies the
    // formation joins as a physical leader instead of splitting it.
    if (first_step && configured == Role::Pilot && in.affine.valid && in.affine.source_id != id) acting = Role::Leader;
    first_step = false;
    maybeTakeOver(in);
    switch (acting) {
      case Role::Pilot: stepPilot(in, out); break;
      case Role::Virtual: stepVirtual(in, out); break;
      case Role::Leader: stepLeader(in, out); break;
      case Role::Follower: stepFollower(in, out); break;
    }
    if (out.has_affine) {
      last_affine = out.affine;
      have_last_affine = true;
      last_affine_t_s = in.t_s;
    }
    return out;
  }
};

AgentBrain::AgentBrain(const scenario::ScenarioSpec& spec, const formation::StressDesign& stress,
                       const dynamics::Airframe& airframe, int id)
    : impl_(std::make_unique<Impl>(spec, stress, airframe, id)) {}
AgentBrain::~AgentBrain() = default;
AgentBrain::AgentBrain(AgentBrain&&) noexcept = default;

Outputs AgentBrain::step(const Inputs& in) { return impl_->step(in); }
int AgentBrain::id() const { return impl_->id; }
scenario::Role AgentBrain::configuredRole() const { return impl_->configured; }
scenario::Role AgentBrain::actingRole() const { return impl_->acting; }
bool AgentBrain::physical() const { return impl_->spec.isPhysical(impl_->id); }
const std::vector<int>& AgentBrain::neighbourIds() const { return impl_->neighbour_ids; }
const std::vector<int>& AgentBrain::affineSources() const { return impl_->affine_sources; }

}  // namespace swarm::autonomy
