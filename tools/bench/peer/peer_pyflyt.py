#!/usr/bin/env python3
"""The peer benchmark: N drones in PyFlyt (quadrotors on PyBullet, the physics
engine of gym-pybullet-drones), flown headless for a given simulated time, as
fast as the machine allows; prints the real-time factor (simulated s / wall s).

  peer_pyflyt.py --drones 7,25,100 --sim-s 150,5,5 [--physics-hz 200]
                 [--control-hz 100] [--json FILE]

What each point flies, chosen to match tools/swarm-bench's side (the
scale_grid scenario: a grid 2.5 m apart, take off to 2 m in 5 s, then along
+x at 1.5 m/s):
  - N PyFlyt "quadx" drones (its Crazyflie model) on a grid 2.5 m apart, on
    the ground, in one PyBullet world in DIRECT mode (no GUI, no rendering);
  - every control period (1/control_hz s, 100 Hz like our agents) a new
    position setpoint per drone, written from Python: climb to 2 m over 5 s,
    then move along +x at 1.5 m/s; PyFlyt's cascaded PID (position, velocity,
    attitude, rate) runs at that rate inside the drone model;
  - PyBullet integrates rigid-body physics at physics_hz, with PyFlyt's
    motor, drag and contact model, and PyFlyt collects every contact pair
    each physics step. 200 Hz by default: PyFlyt wants physics_hz to be a
    multiple of control_hz and is tuned for 240 Hz; at our simulator's 1 kHz
    its drones flew away (measured: 561 m up after 10 s), so a point whose
    drones end more than MAX_TRACKING_ERROR_M from their setpoint reports an
    error instead of a figure. Ours integrates 1 ms steps (5x as many).
What it does not simulate, and ours does: range sensing (no rays are cast;
ours casts 32 beams per drone per tick into an OctoMap), the formation
control law and neighbour exchange (our agents are separate processes that
talk over LCM multicast), message logging and the report. So the peer does
less work per drone-second than our lockstep run; the figure is an anchor,
not a like-for-like race.

Timing: one drone flies 0.1 s untimed first (PyFlyt's PIDs are compiled by
numba on their first call, seconds of CPU that would land in the first
point); then the wall time of each point's stepping loop only (time.perf_counter around
the loop), and its CPU time (time.process_time: on a loaded machine the two
part); building the world (loading URDFs) is reported apart as setup_s.
"""
from __future__ import annotations

import argparse
import contextlib
import importlib.metadata
import json
import math
import os
import sys
import time

ALTITUDE_M = 2.0         # [m] setpoint altitude after take-off
TAKEOFF_S = 5.0          # [s] climb time
CRUISE_MPS = 1.5         # [m/s] along +x after take-off
SPACING_M = 2.5          # [m] grid spacing
START_Z_M = 0.1          # [m] start height (PyFlyt spawns the body's origin here)
MAX_TRACKING_ERROR_M = 3.0  # [m] beyond this at the end the flight diverged (a 1.5 m/s ramp lags ~1.7 m)


def int_list(text: str) -> list[int]:
    try:
        values = [int(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected integers separated by commas, got '{text}'")
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"expected positive integers, got '{text}'")
    return values


def float_list(text: str) -> list[float]:
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got '{text}'")
    if not values or min(values) <= 0:
        raise argparse.ArgumentTypeError(f"expected positive numbers, got '{text}'")
    return values


def grid(n: int):
    """n start positions on a square-ish grid SPACING_M apart, [m] world frame."""
    cols = math.ceil(math.sqrt(n))
    return [((i % cols) * SPACING_M, (i // cols) * SPACING_M, START_Z_M) for i in range(n)]


def setpoint(p0, t_s: float):
    """PyFlyt mode 7 setpoint [x, y, yaw, z] for a drone that started at p0, at t_s."""
    climb = min(t_s / TAKEOFF_S, 1.0)
    z = p0[2] + (ALTITUDE_M - p0[2]) * climb
    x = p0[0] + CRUISE_MPS * max(t_s - TAKEOFF_S, 0.0)
    return [x, p0[1], 0.0, z]


@contextlib.contextmanager
def stdout_silenced():
    """Sends file descriptor 1 to /dev/null: PyBullet's C code and PyFlyt print
    banners and cursor escapes there on every world they build."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def fly(drones: int, sim_s: float, physics_hz: int, control_hz: int) -> dict:
    import warnings

    import numpy as np

    with stdout_silenced():  # pybullet prints its build time on import
        from PyFlyt.core import Aviary

    # The docstring says why physics_hz is not PyFlyt's 240 Hz; its warning says it once per point.
    warnings.filterwarnings("ignore", message="Physics_hz is currently")

    t_setup = time.perf_counter()
    starts = grid(drones)
    with stdout_silenced():
        env = Aviary(
            start_pos=np.array(starts, dtype=float),
            start_orn=np.zeros((drones, 3)),
            drone_type="quadx",
            drone_options={"control_hz": control_hz},
            render=False,
            physics_hz=physics_hz,
            seed=1,
        )
    env.set_mode(7)
    setup_s = time.perf_counter() - t_setup
    control_steps = round(sim_s * control_hz)
    dt_s = 1.0 / control_hz
    setpoints = np.zeros((drones, 4))
    t0, c0 = time.perf_counter(), time.process_time()
    for k in range(control_steps):
        t_s = (k + 1) * dt_s  # the setpoint for the end of this control period
        for i, p0 in enumerate(starts):
            setpoints[i] = setpoint(p0, t_s)
        env.set_all_setpoints(setpoints)
        env.step()
    wall_s, cpu_s = time.perf_counter() - t0, time.process_time() - c0
    # Where the drones ended against their last setpoint: shows that they flew.
    p_W = np.array([env.state(i)[3] for i in range(drones)])
    err_m = np.linalg.norm(p_W - setpoints[:, [0, 1, 3]], axis=1)  # setpoint: x, y, yaw, z
    simulated_s = env.elapsed_time
    env.disconnect()
    point = {
        "drones": drones,
        "simulated_s": simulated_s,
        "control_steps": control_steps,
        "wall_s": wall_s,
        "cpu_s": cpu_s,
        "setup_s": setup_s,
        "realtime_factor": simulated_s / wall_s,
        "mean_altitude_m": float(p_W[:, 2].mean()),
        "mean_x_advance_m": float((p_W[:, 0] - np.array([s[0] for s in starts])).mean()),
        "setpoint_error_max_m": float(err_m.max()),
    }
    if not np.isfinite(err_m).all() or err_m.max() > MAX_TRACKING_ERROR_M:
        # A diverged flight is no benchmark of a flight: no figure.
        point["error"] = (f"the drones did not follow their setpoints (max error {err_m.max():.1f} m > "
                          f"{MAX_TRACKING_ERROR_M} m): physics diverged at {physics_hz} Hz")
        del point["realtime_factor"]
    return point


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--drones", type=int_list, required=True, help="drone counts, e.g. 7,25,100")
    ap.add_argument("--sim-s", type=float_list, required=True,
                    help="simulated seconds per point (one value for all, or one per drone count)")
    ap.add_argument("--physics-hz", type=int, default=200, help="PyBullet step rate [Hz] (ours: 1000)")
    ap.add_argument("--control-hz", type=int, default=100, help="setpoint and PID rate [Hz] (ours: 100)")
    ap.add_argument("--json", help="write the figures here as JSON")
    a = ap.parse_args()
    if len(a.sim_s) not in (1, len(a.drones)):
        ap.error(f"--sim-s has {len(a.sim_s)} values for {len(a.drones)} drone counts")
    if a.control_hz < 1 or a.physics_hz % a.control_hz != 0:
        ap.error(f"--physics-hz {a.physics_hz} must be a multiple of --control-hz {a.control_hz} (PyFlyt needs it)")
    sims = a.sim_s * len(a.drones) if len(a.sim_s) == 1 else a.sim_s
    version = importlib.metadata.version("PyFlyt")
    engine = "pybullet " + importlib.metadata.version("pybullet")
    print(f"peer: PyFlyt {version} ({engine}), DIRECT (headless), physics {a.physics_hz} Hz, "
          f"control {a.control_hz} Hz, position setpoints, no range sensing", flush=True)
    t_warm = time.perf_counter()
    fly(1, 0.1, a.physics_hz, a.control_hz)
    print(f"peer: numba compilation (one drone, 0.1 s, untimed): {time.perf_counter() - t_warm:.1f} s", flush=True)
    points = []
    for n, s in zip(a.drones, sims):
        p = fly(n, s, a.physics_hz, a.control_hz)
        points.append(p)
        if "error" in p:
            print(f"peer PyFlyt {version}: {n:4d} drones: no figure: {p['error']}", flush=True)
            continue
        print(f"peer PyFlyt {version}: {n:4d} drones, {p['simulated_s']:.1f} sim s in {p['wall_s']:.2f} wall s: "
              f"real-time factor {p['realtime_factor']:.3f} (CPU {p['cpu_s']:.2f} s, setup {p['setup_s']:.2f} s; end: altitude "
              f"{p['mean_altitude_m']:.2f} m, x advance {p['mean_x_advance_m']:.2f} m, "
              f"max setpoint error {p['setpoint_error_max_m']:.2f} m)", flush=True)
    out = {
        "peer": "PyFlyt",
        "version": version,
        "engine": engine,
        "physics_hz": a.physics_hz,
        "control_hz": a.control_hz,
        "workload": "quadx drones on a 2.5 m grid, position setpoints at control_hz (climb to 2 m in 5 s, "
                    "then +x at 1.5 m/s), PyBullet DIRECT; no range sensing, no messaging, no log",
        "points": points,
    }
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
            f.write("\n")
    return 1 if any("error" in p for p in points) else 0


if __name__ == "__main__":
    sys.exit(main())
