#!/usr/bin/env python3
"""A follower drone's controller in Python, in place of swarm-agent.

    build/bin/swarm-launch config/scenarios/paper_free_space.yaml --mode lockstep \
        --agent-cmd 4="build/bin/swarm-python examples/python_follower.py"

swarm-launch runs it with swarm-agent's arguments (--id, --scenario,
--formation with the designed stress, --lcm-url, --mode, --publish-report...).
It speaks swarm-agent's channels and lockstep protocol:
  reads   SWARM_SENSE_<id> (own state), SWARM_AFFINE (the formation's A, b),
          SWARM_POSE_<j> (neighbours), SWARM_TICK (end of the run)
  writes  SWARM_POSE_<id>, SWARM_CMD_<id> (thrust + attitude), SWARM_STATUS_<id>
Lockstep: for tick k it waits for its state of tick k and the neighbours'
poses of tick k-1, computes from those, and answers with its command of k.

The law is Theorem 3 of the stress-matrix paper (time-varying leaders):
  u_i = -(1/gamma_i) sum_j w_ij (alpha (p_i - p_j) - u_j) - k sat((p_i - p*_i)/phi)
with u_j the velocity neighbour j shares (agent_pose_t.v_cmd_W): its law's
nominal velocity, without its robust term, which each drone keeps to itself
as swarm-agent does (the README's first departure from the paper). This example
has no obstacle or drone-drone avoidance: fly it in free space.
"""
import argparse
import json
import math
import os
import signal
import sys
import time

import lcm
import numpy as np
import yaml

import swarmmsg

GRAVITY_MPS2 = 9.81
STATUS_PERIOD_S = 0.1      # 10 Hz, as swarm-agent
GROUND_FADE_M = 0.4        # below this height climb straight up first
MAX_EXTRAPOLATION_S = 0.1  # bring a message at most this far forward in time
HISTORY = 8                # ticks of neighbours' poses and of the affine parameters kept
STALE_TICKS = 20           # a neighbour's pose older than this is not used (swarm-agent: 0.2 s at 100 Hz)


def parse_args():
    p = argparse.ArgumentParser(description="Python follower agent (swarm-agent's arguments)")
    p.add_argument("--id", type=int, required=True)
    p.add_argument("--scenario", required=True)
    p.add_argument("--formation", required=True, help="formation file with the stress (swarm-launch writes it)")
    p.add_argument("--lcm-url", required=True)
    p.add_argument("--mode", choices=["lockstep", "realtime"], required=True)
    p.add_argument("--duration", type=float)
    p.add_argument("--agents", type=int)
    p.add_argument("--auth-key")
    p.add_argument("--publish-report", default="")
    a = p.parse_args()
    if a.auth_key:
        p.error("signed runs (--auth-key) are not supported by this example")
    if a.mode != "lockstep":
        p.error("this example answers the lockstep protocol only (--mode lockstep)")
    return a


class Config:
    """What the law needs from the scenario, the formation file and the airframe."""

    def __init__(self, args):
        with open(args.scenario) as f:
            sc = yaml.safe_load(f)["scenario"]
        with open(args.formation) as f:
            fm = yaml.safe_load(f)["formation"]
        with open(os.path.join(os.path.dirname(args.scenario), sc["airframe"])) as f:
            af = yaml.safe_load(f)
        self.id = args.id
        self.dim = fm["dimension"]
        self.nominal = np.array([list(r) + [0.0] * (3 - len(r)) for r in fm["nominal"]])
        if not 1 <= self.id <= len(self.nominal) or self.id in fm["leaders"]:
            raise SystemExit(f"python_follower: agent {self.id} is not a follower of this formation")
        omega = np.array(fm["stress"])
        self.gamma = omega[self.id - 1, self.id - 1]
        # w_ij = -Omega_ij: the neighbours are the nonzero entries of row i.
        self.weights = {j + 1: -omega[self.id - 1, j] for j in range(len(omega))
                        if j != self.id - 1 and abs(omega[self.id - 1, j]) > 1e-12}
        roles = sc.get("roles", {})
        self.affine_sources = [roles.get("pilot", 1)] + list(roles.get("successors", []))
        self.altitude_m = sc["mission"]["altitude_m"]
        fol = sc.get("control", {}).get("follower", {})
        veh = sc.get("control", {}).get("vehicle", {})
        self.alpha = fol.get("alpha", 1.0)
        self.k_robust = fol.get("k_robust", 0.05)
        self.phi_m = fol.get("boundary_layer_m", 0.1)
        self.max_speed_mps = fol.get("max_speed_mps", 5.0)
        self.max_accel_mps2 = fol.get("max_accel_mps2", 4.0)
        self.k_velocity = veh.get("velocity_gain", 2.5)
        self.k_altitude = veh.get("altitude_gain", 6.0)
        self.d_altitude = veh.get("altitude_damping", 4.0)
        self.max_horiz_accel_mps2 = veh.get("max_accel_mps2", 4.0)
        self.ff_smoothing = veh.get("feed_forward_smoothing", 1.0)
        self.mass_kg = af["mass_kg"]
        self.drag_linear_Ns_per_m = np.array(af.get("drag_linear_Ns_per_m", [0.0] * 3))
        self.drag_quadratic_Ns2_per_m2 = np.array(af.get("drag_quadratic_Ns2_per_m2", [0.0] * 3))
        # The simulator rejects a setpoint above the rotors' thrust: keep 10% in reserve.
        self.max_thrust_N = 0.9 * 4 * af["k_thrust_N_per_rad2s2"] * af["motor_max_rad_s"] ** 2
        self.max_tilt_rad = math.radians(af.get("max_tilt_deg", 35.0))
        self.lockstep_timeout_s = sc.get("timing", {}).get("lockstep_timeout_s", 1.0)
        # Theorem 3 is implicit (u_i depends on the u_j): each tick is one
        # Jacobi sweep, relaxed so that it contracts (as swarm-agent does).
        followers = [j for j in range(len(omega)) if j + 1 not in fm["leaders"]]
        o_ff = omega[np.ix_(followers, followers)]
        d = 1.0 / np.sqrt(np.diag(o_ff))
        self.relaxation = min(1.0, 1.8 / np.linalg.eigvalsh(d[:, None] * o_ff * d[None, :]).max())


def clamp_norm(v, limit):
    n = np.linalg.norm(v)
    return v * (limit / n) if n > limit else v


def at_or_before(history, k):
    """The newest message of `history` (newest first) whose tick is <= k."""
    return next((m for m in history if m.tick <= k), None)


def target(affine, r, t_s):
    """p*, v* = A r + b, A_dot r + b_dot, brought from the message's time to t_s."""
    tau = min(max(t_s - affine.utime * 1e-6, 0.0), MAX_EXTRAPOLATION_S)
    A, A_dot, A_ddot = (np.array(m) for m in (affine.A, affine.A_dot, affine.A_ddot))
    b, b_dot, b_ddot = (np.array(v) for v in (affine.b, affine.b_dot, affine.b_ddot))
    A_t = A + A_dot * tau + 0.5 * A_ddot * tau ** 2
    b_t = b + b_dot * tau + 0.5 * b_ddot * tau ** 2
    return A_t @ r + b_t, (A_dot + A_ddot * tau) @ r + b_dot + b_ddot * tau


def setpoint(a_des_W, v_W, q_WB, cfg):
    """Acceleration -> collective thrust [N] and attitude (w, x, y, z), yaw 0."""
    # Rotor force: m (a + g) plus the air drag to overcome (body ~ world axes near hover, yaw 0).
    drag_W = cfg.drag_linear_Ns_per_m * v_W + cfg.drag_quadratic_Ns2_per_m2 * v_W * np.abs(v_W)
    f_W = cfg.mass_kg * (a_des_W + np.array([0.0, 0.0, GRAVITY_MPS2])) + drag_W
    f_W[2] = min(max(f_W[2], 0.3 * cfg.mass_kg * GRAVITY_MPS2), cfg.max_thrust_N)
    h_max = min(f_W[2] * math.tan(cfg.max_tilt_rad), math.sqrt(cfg.max_thrust_N ** 2 - f_W[2] ** 2))
    f_W[:2] = clamp_norm(f_W[:2], h_max)
    z_B = f_W / np.linalg.norm(f_W)
    x_B = np.cross([0.0, 1.0, 0.0], z_B)
    x_B /= np.linalg.norm(x_B)
    y_B = np.cross(z_B, x_B)
    R = np.column_stack([x_B, y_B, z_B])  # body to world; yaw 0, tilt < 90 deg: trace > -1
    w = 0.5 * math.sqrt(1.0 + R.trace())
    q = [w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w)]
    # Thrust along the body z axis the drone has now (it turns towards z_B).
    qw, qx, qy, qz = q_WB
    z_now = np.array([2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), 1 - 2 * (qx * qx + qy * qy)])
    return min(max(float(f_W @ z_now), 0.0), cfg.max_thrust_N), q


class Follower:
    def __init__(self, args, cfg):
        self.cfg, self.args = cfg, args
        self.lc = lcm.LCM(args.lcm_url)
        self.sense = None           # newest drone_sense_t
        self.affines = []           # newest first
        self.poses = {j: [] for j in cfg.weights}
        self.run_ended = False
        self.dt_s = 0.01            # control period, from SWARM_TICK
        self.stop_signal = 0
        self.v_prev = None          # the Jacobi sweep's last velocity
        self.a_ff = np.zeros(3)     # the formation velocity's rate, smoothed (acceleration feed-forward)
        self.seq = {"pose": 0, "cmd": 0}
        self.sent = {}              # channel -> messages published (the launcher audits the log with it)
        self.ticks = 0
        self.last_status_s = 0.0
        self.lcm_errors = 0         # handle_timeout() failures in a row
        self.lc.subscribe(f"SWARM_SENSE_{cfg.id}", self.on_sense)
        self.lc.subscribe("SWARM_AFFINE", self.on_affine)
        self.lc.subscribe("SWARM_TICK", self.on_tick)
        for j in cfg.weights:
            self.lc.subscribe(f"SWARM_POSE_{j}", self.on_pose)

    # --- receiving ---------------------------------------------------------
    def on_sense(self, channel, data):
        m = swarmmsg.drone_sense_t.decode(data)
        if m.drone_id == self.cfg.id and (self.sense is None or m.tick >= self.sense.tick):
            self.sense = m

    def on_affine(self, channel, data):
        m = swarmmsg.affine_t.decode(data)
        if m.source_id in self.cfg.affine_sources:
            self.affines = sorted([m] + self.affines, key=lambda a: a.tick, reverse=True)[:HISTORY]

    def on_pose(self, channel, data):
        m = swarmmsg.agent_pose_t.decode(data)
        if m.agent_id in self.poses and channel == f"SWARM_POSE_{m.agent_id}":
            self.poses[m.agent_id] = sorted([m] + self.poses[m.agent_id], key=lambda p: p.tick, reverse=True)[:HISTORY]

    def on_tick(self, channel, data):
        m = swarmmsg.sim_tick_t.decode(data)
        self.dt_s = m.dt_control_us * 1e-6 if m.dt_control_us > 0 else self.dt_s
        if not m.running:
            self.run_ended = True

    def handle(self, timeout_ms):
        """LCM's handle_timeout(). A stop signal interrupts its wait with an
        error (EINTR) before the handler has run: only errors in a row are real."""
        try:
            self.lc.handle_timeout(timeout_ms)
            self.lcm_errors = 0
        except OSError:
            self.lcm_errors += 1
            if self.lcm_errors > 3:
                raise

    # --- publishing --------------------------------------------------------
    def publish(self, channel, msg):
        self.lc.publish(channel, msg.encode())
        self.sent[channel] = self.sent.get(channel, 0) + 1

    def status(self, state, detail=""):
        s = swarmmsg.agent_status_t()
        s.utime = self.sense.utime if self.sense else 0
        s.wall_utime = int(time.time() * 1e6)
        s.agent_id, s.role, s.state, s.pid, s.ticks = self.cfg.id, swarmmsg.agent_pose_t.ROLE_FOLLOWER, state, os.getpid(), self.ticks
        # Says which controller flies this drone (the test checks it).
        s.detail = f"python_follower.py (Python {sys.version.split()[0]})" + (f": {detail}" if detail else "")
        self.publish(f"SWARM_STATUS_{self.cfg.id}", s)
        self.last_status_s = time.monotonic()

    # --- lockstep ----------------------------------------------------------
    def inputs_in(self, k):
        """Whether the neighbours' poses and the parameters of tick k-1 are in.
        Like swarm-agent, it waits only for senders heard within 3 ticks."""
        newest = [h[0].tick for h in self.poses.values() if h] + ([self.affines[0].tick] if self.affines else [])
        return all(not (k - 3 <= t < k - 1) for t in newest)

    def wait_for_tick(self, k):
        give_up = time.monotonic() + self.cfg.lockstep_timeout_s
        while not (self.stop_signal or self.run_ended):
            have_state = self.sense is not None and self.sense.tick >= k
            if have_state and (self.inputs_in(k) or time.monotonic() > give_up):
                return True
            self.handle(10)
            if time.monotonic() - self.last_status_s >= STATUS_PERIOD_S:
                self.status(swarmmsg.agent_status_t.STATE_RUNNING)
        return False

    # --- the law -----------------------------------------------------------
    def step(self, k):
        cfg, st = self.cfg, self.sense.state
        t_s, dt_s = self.sense.utime * 1e-6, self.dt_s
        p, v = np.array(st.p_W), np.array(st.v_W)
        r_i = cfg.nominal[cfg.id - 1]
        affine = at_or_before(self.affines, k - 1)
        p_star, v_star = target(affine, r_i, t_s) if affine else (np.array([p[0], p[1], cfg.altitude_m]), np.zeros(3))
        mask = np.array([1.0, 1.0, 0.0]) if cfg.dim == 2 else np.ones(3)
        total = np.zeros(3)
        for j, w in cfg.weights.items():
            pose = at_or_before(self.poses[j], k - 1)
            if pose is not None and k - pose.tick <= STALE_TICKS:
                # Brought to this tick along the velocity it shared.
                age_s = min((k - pose.tick) * dt_s, MAX_EXTRAPOLATION_S)
                p_j, u_j = np.array(pose.p_W) + np.array(pose.v_cmd_W) * age_s, np.array(pose.v_cmd_W)
            elif affine is not None:   # silent neighbour: it stands at its target
                p_j, u_j = target(affine, cfg.nominal[j - 1], t_s)
            else:
                continue
            total += w * (cfg.alpha * (p - p_j) - u_j)
        e = (p - p_star) * mask
        robust = cfg.k_robust * e / max(np.linalg.norm(e), cfg.phi_m)   # k sat(e / phi)
        u = (-total / cfg.gamma - robust) * mask
        # One relaxed Jacobi sweep, then the follower's speed and acceleration limits.
        first_sweep = self.v_prev is None
        v_prev = v * mask if first_sweep else self.v_prev
        v_form = v_prev + cfg.relaxation * (u - v_prev)
        v_form = v_prev + clamp_norm(clamp_norm(v_form, cfg.max_speed_mps) - v_prev, cfg.max_accel_mps2 * dt_s)
        self.v_prev = v_form
        # What the neighbours feed forward: the same velocity less the robust
        # term (shared, it would reach every follower through Omega_ff^-1 Gamma).
        v_shared = clamp_norm(v_form + robust * mask, cfg.max_speed_mps)
        # Velocity loop with the formation velocity's rate fed forward (as
        # swarm-agent: without it the follower lags its targets through a
        # rotation); altitude held on its own in a 2D formation.
        rate = np.zeros(3) if first_sweep else clamp_norm((v_form - v_prev) / dt_s, cfg.max_horiz_accel_mps2)
        self.a_ff += cfg.ff_smoothing * (rate - self.a_ff)
        a_des = self.a_ff + cfg.k_velocity * (v_form - v)
        z_ref = cfg.altitude_m if cfg.dim == 2 else p_star[2]
        a_des[2] = cfg.k_altitude * (z_ref - p[2]) + cfg.d_altitude * (v_star[2] * (cfg.dim == 3) - v[2])
        fade = min(max((p[2] - 0.1) / GROUND_FADE_M, 0.0), 1.0)
        a_des[:2] = clamp_norm(a_des[:2], cfg.max_horiz_accel_mps2) * fade
        thrust_N, q_sp = setpoint(a_des, v, st.q_WB, cfg)
        self.send(k, t_s, p, v, v_form, v_shared, a_des, thrust_N, q_sp)

    def send(self, k, t_s, p, v, v_form, v_shared, a_des, thrust_N, q_sp):
        pose = swarmmsg.agent_pose_t()
        pose.utime, pose.tick, pose.seq, pose.agent_id = int(round(t_s * 1e6)), k, self.seq["pose"], self.cfg.id
        pose.role = swarmmsg.agent_pose_t.ROLE_FOLLOWER
        pose.flags = swarmmsg.agent_pose_t.FLAG_AIRBORNE if p[2] > 0.05 else 0
        pose.p_W, pose.v_W, pose.v_cmd_W, pose.a_W = (list(map(float, x)) for x in (p, v, v_shared, a_des))
        self.publish(f"SWARM_POSE_{self.cfg.id}", pose)
        cmd = swarmmsg.command_t()
        cmd.utime, cmd.tick, cmd.seq, cmd.drone_id = pose.utime, k, self.seq["cmd"], self.cfg.id
        cmd.mode = swarmmsg.command_t.MODE_FLY
        cmd.thrust_N, cmd.q_sp_WB, cmd.yaw_rate_sp = thrust_N, [float(x) for x in q_sp], 0.0
        cmd.a_des_W, cmd.v_des_W = list(map(float, a_des)), list(map(float, v_form))
        self.publish(f"SWARM_CMD_{self.cfg.id}", cmd)
        self.seq["pose"] += 1
        self.seq["cmd"] += 1
        self.ticks += 1

    def run(self):
        while not (self.stop_signal or self.run_ended) and self.sense is None:
            self.status(swarmmsg.agent_status_t.STATE_READY)   # the simulator starts once all are ready
            self.handle(int(STATUS_PERIOD_S * 1000))
        last = -1
        while not (self.stop_signal or self.run_ended):
            k = max(last + 1, self.sense.tick)
            if self.wait_for_tick(k):
                self.step(k)
                last = k
        why = "run ended" if self.run_ended else f"stopped by signal {self.stop_signal}"
        self.status(swarmmsg.agent_status_t.STATE_DONE, why)
        return 0 if self.run_ended else 130   # as swarm-agent: 130 when stopped before the end


def write_report(path, follower):
    """What was published per channel, in swarm-agent's format (the launcher audits the log with it)."""
    if not path:
        return
    report = {"process": f"agent-{follower.cfg.id}", "pid": os.getpid(),
              "channels": {ch: {"sent": n, "failed": 0} for ch, n in follower.sent.items()}}
    with open(path + ".tmp", "w") as f:
        json.dump(report, f)
    os.replace(path + ".tmp", path)


def main():
    args = parse_args()
    try:
        cfg = Config(args)
    except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError) as e:
        raise SystemExit(f"python_follower: cannot read the scenario {args.scenario} or the formation "
                         f"{args.formation}: {type(e).__name__} {e}")
    follower = Follower(args, cfg)

    def on_signal(signum, frame):
        follower.stop_signal = signum
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    rc = follower.run()
    write_report(args.publish_report, follower)
    return rc


if __name__ == "__main__":
    sys.exit(main())
