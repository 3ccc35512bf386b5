#!/usr/bin/env python3
"""The peer benchmark (tools/bench/peer) end to end, as tools/swarm-bench runs it.

Always: bad arguments are refused with a message; an install that cannot
happen leaves {"error": reason} and exit 3, and swarm-bench-summary then
prints "peer: not measured (reason)" beside our figure, never a number.
With build/peer-venv installed (tools/swarm-bench installs it): 2 PyFlyt drones
fly 2 simulated s; the JSON names the pinned version, holds the steps the
control rate implies and a real-time factor that is simulated / wall time, the
drones climbed toward their setpoint, and the summary prints that figure beside
ours. Without the venv that part is skipped (exit 77, ctest: "Skipped").
"""
import argparse
import json
import os
import re
import subprocess
import sys

SKIP = 77


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=240, **kw)


def check(cond, what):
    if not cond:
        print(f"FAIL: {what}")
        sys.exit(1)
    print(f"ok: {what}")


def sweep_with_ours(path, drones, factor):
    """A sweep JSON with one lockstep figure of ours, for the summary's side-by-side row."""
    with open(path, "w") as f:
        json.dump({"points": [{"agents": drones, "lockstep_sim_s_per_wall_s": factor}]}, f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--peer-bench", required=True)
    ap.add_argument("--venv", required=True)
    ap.add_argument("--summary", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    here = os.path.dirname(os.path.abspath(a.peer_bench))
    sweep = os.path.join(a.out, "sweep.json")
    sweep_with_ours(sweep, 2, 12.5)

    # Bad input: the runner and the flight script say what is wrong.
    r = run([a.peer_bench, "--drones", "2"])
    check(r.returncode == 2 and "--json are required" in r.stderr, "peer-bench without --sim-s/--json is refused")
    r = run([sys.executable, os.path.join(here, "peer_pyflyt.py"), "--drones", "0", "--sim-s", "1"])
    check(r.returncode == 2 and "positive integers" in r.stderr, "peer_pyflyt.py refuses 0 drones")
    r = run([sys.executable, os.path.join(here, "peer_pyflyt.py"), "--drones", "2,3", "--sim-s", "1,2,3"])
    check(r.returncode == 2 and "3 values for 2 drone counts" in r.stderr, "peer_pyflyt.py refuses mismatched --sim-s")
    r = run([sys.executable, os.path.join(here, "peer_pyflyt.py"), "--drones", "2", "--sim-s", "1",
             "--physics-hz", "240"])
    check(r.returncode == 2 and "multiple of --control-hz" in r.stderr, "peer_pyflyt.py refuses 240 Hz physics at 100 Hz control")

    # An install that cannot happen (a venv under /proc): a reason, never a figure.
    failed = os.path.join(a.out, "peer-failed.json")
    r = run([a.peer_bench, "--venv", "/proc/no-venv-here", "--drones", "2", "--sim-s", "1", "--json", failed])
    check(r.returncode == 3, f"failed install exits 3 (got {r.returncode}: {r.stderr.strip()})")
    with open(failed) as f:
        reason = json.load(f).get("error", "")
    check(reason.startswith("install into /proc/no-venv-here failed"), f"failed install leaves its reason: {reason!r}")
    r = run([a.summary, "--sweep", sweep, "--peer", failed])
    row = [line for line in r.stdout.splitlines() if line.strip().startswith("2 drones")]
    check(len(row) == 1 and "ours 12.50 (lockstep)" in row[0] and "peer: not measured (install into" in row[0],
          f"summary prints ours beside 'peer: not measured (reason)': {row}")

    with open(os.path.join(here, "requirements.txt")) as f:
        pinned = re.search(r"^PyFlyt==(\S+)", f.read(), re.M).group(1)
    stamp = os.path.join(a.venv, ".requirements-installed")
    with open(os.path.join(here, "requirements.txt")) as f, \
         open(stamp) if os.path.exists(stamp) else open(os.devnull) as g:
        installed = f.read() == g.read()
    if not installed:
        print(f"SKIP: the peer flight: {a.venv} is not installed (tools/swarm-bench installs it on first use, "
              f"or: {a.peer_bench} --drones 2 --sim-s 1 --json /tmp/peer.json)")
        return SKIP

    flown = os.path.join(a.out, "peer.json")
    r = run([a.peer_bench, "--venv", a.venv, "--drones", "2", "--sim-s", "2", "--json", flown])
    print(r.stdout + r.stderr)
    check(r.returncode == 0, "2 drones fly 2 s")
    with open(flown) as f:
        peer = json.load(f)
    check(peer["peer"] == "PyFlyt" and peer["version"] == pinned, f"names the pinned peer PyFlyt {pinned}")
    check(peer["control_hz"] == 100 and peer["physics_hz"] % 100 == 0, "control at 100 Hz, physics a multiple of it")
    (p,) = peer["points"]
    check(p["drones"] == 2 and abs(p["simulated_s"] - 2.0) < 1e-9 and p["control_steps"] == 200,
          f"2 drones, 2.0 simulated s in 200 control steps: {p['simulated_s']}, {p['control_steps']}")
    check(p["wall_s"] > 0 and abs(p["realtime_factor"] - p["simulated_s"] / p["wall_s"]) < 1e-9,
          f"real-time factor is simulated / wall time: {p['realtime_factor']:.3f}")
    # The setpoint climbs from 0.1 m to 0.86 m in 2 s: a drone that did not fly stays at 0.1 m.
    check(p["mean_altitude_m"] > 0.25 and p["setpoint_error_max_m"] < 3.0,
          f"the drones climbed after their setpoints: {p['mean_altitude_m']:.2f} m, "
          f"error {p['setpoint_error_max_m']:.2f} m")
    r = run([a.summary, "--sweep", sweep, "--peer", flown])
    row = [line for line in r.stdout.splitlines() if line.strip().startswith("2 drones")]
    check(len(row) == 1 and f"peer PyFlyt {pinned}: {p['realtime_factor']:.2f}" in row[0],
          f"summary prints the peer's figure beside ours: {row}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
