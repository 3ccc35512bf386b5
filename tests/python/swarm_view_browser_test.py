"""swarm-view in a real browser (Debian's headless Chromium): a short
lockstep flight of the paper's formation with the live view and a page
attached, then the same flight's log played back.
  - live: the page shows the run's 7 agents with their roles, at the
    positions the log has for the tick it shows, and they move;
    the screenshot is not blank and has the pilot's and followers' colours;
  - the view does not change the flight: the lockstep logs with and without
    it have equal digests (tools/sweep/swarm_sweep.py log_digest);
  - log: pause and seek land on the requested time and show the log's
    positions there, play at 4x advances the clock;
  - swarm-launch --view PORT runs the view for the run and stops it after;
  - swarm-view exits 0 on SIGTERM and SIGINT, 2 on bad input."""
import json
import os
import signal
import socket
import subprocess
import sys
import time

import numpy as np
from PIL import Image

from headless_chromium import Page
from run_support import args, check, finish, processes_running, stop_process
from swarm.log_frames import read_log

a = args()
sys.path.insert(0, os.path.join(a.src, "tools", "sweep"))
import swarm_sweep  # noqa: E402  (log_digest: what the determinism tests compare)

URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"  # both flights and the view
DURATION_S = 10
PORT = 8765
ROLES = {1: "pilot", 2: "virtual", 3: "virtual", 4: "follower", 5: "follower", 6: "follower", 7: "follower"}
STATE = "JSON.stringify({t: swarmState.t_s, tick: swarmState.tick, agents: swarmState.agents})"


def flight_argv(name):
    return [f"{a.bin}/swarm-launch", os.path.join(a.src, "config/scenarios/paper_free_space.yaml"), "--mode",
            "lockstep", "--duration", str(DURATION_S), "--lcm-url", URL, "--out", os.path.join(a.out, name), "--quiet"]


def start_view(*extra):
    view = subprocess.Popen([f"{a.bin}/swarm-view", "--port", str(PORT), *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=a.src)
    line = view.stdout.readline()
    if line.startswith("swarm-view: obstacles: "):  # a log's world is read before the server starts
        line = view.stdout.readline()
    check(line.startswith(f"swarm-view: http://127.0.0.1:{PORT}/"), f"swarm-view listening: {line.strip()!r}")
    return view


def poses_by_tick(log):
    """{agent id: {tick: p_W}} from the log."""
    frames = read_log(log, channels={f"SWARM_POSE_{i}" for i in ROLES})
    return {i: {int(r.tick): (r.p_W_0, r.p_W_1, r.p_W_2) for r in frames[f"SWARM_POSE_{i}"].itertuples()}
            for i in ROLES}


def port_open(port):
    """Whether something accepts TCP connections on 127.0.0.1:port."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.settimeout(0.5)
        return sock.connect_ex(("127.0.0.1", port)) == 0


def matches_log(sample, poses):
    """Whether every agent the page shows is where the log has it at the tick
    shown (the newest pose then is of that tick or the one before)."""
    for i, agent in sample["agents"].items():
        near = [poses[int(i)].get(k) for k in range(sample["tick"] - 2, sample["tick"] + 2)]
        if not any(p and max(abs(x - y) for x, y in zip(p, agent["p"])) < 1e-6 for p in near):
            return False
    return True


def screenshot_check(path):
    img = np.asarray(Image.open(path).convert("RGB")).astype(int)
    scene = img[200:, :, :]  # below the head-up display (its legend has the role colours too)
    r, g, b = scene[..., 0], scene[..., 1], scene[..., 2]
    lum_std = float((0.3 * r + 0.59 * g + 0.11 * b).std())
    red = int(((r > g + 80) & (r > b + 80)).sum())      # the pilot
    blue = int(((b > r + 60) & (b > g + 30)).sum())     # followers
    check(lum_std > 5.0, f"screenshot {os.path.basename(path)} not blank: luminance std {lum_std:.1f} > 5")
    check(red > 50 and blue > 200, f"screenshot shows the pilot ({red} red pixels > 50) and followers "
                                   f"({blue} blue pixels > 200)")


t_start = time.monotonic()
r = subprocess.run(flight_argv("plain"), capture_output=True, text=True)
check(r.returncode == 0, f"flight without the view: swarm-launch exit {r.returncode} {r.stderr.strip()[-300:]}")
plain_log = os.path.join(a.out, "plain", "swarm.lcmlog")

# Live: the view and the page attached before the flight starts.
view = start_view("--lcm-url", URL)
page = Page()
page.navigate(f"http://127.0.0.1:{PORT}/")
check(page.wait_for("window.swarmState && swarmState.connected", 20) is True, "page connected to /ws")
launch = subprocess.Popen(flight_argv("viewed"), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
samples = []
while launch.poll() is None:
    s = page.evaluate(STATE)
    if s:
        samples.append(json.loads(s))
    time.sleep(0.1)
check(launch.returncode == 0, f"flight with the view: swarm-launch exit {launch.returncode}")
viewed_log = os.path.join(a.out, "viewed", "swarm.lcmlog")
poses = poses_by_tick(viewed_log)
# The last frame reaches the page: at once on an idle machine, later on a
# loaded one (the page, not the view, is behind then).
page.wait_for(f"swarmState.tick >= {max(poses[1]) - 2}", 10)
run = page.evaluate("swarmState.run")
check(run is not None and run["scenario"] == "paper_free_space" and run["agents"] == 7,
      f"page describes the run: {run}")
final = json.loads(page.evaluate(STATE))
shown = {int(i): v["role"] for i, v in final["agents"].items()}
check(shown == ROLES, f"page shows agents {sorted(shown)} with roles {shown}")
samples = [s for s in samples if s["tick"] is not None and s["agents"]]
ticks = sorted({s["tick"] for s in samples})
check(len(ticks) >= 5, f"the page showed {len(ticks)} distinct ticks during the flight (>= 5)")
# Live, the view may drop packets at its socket (a loaded machine: a stale
# SWARM_TICK or pose): every sample shows each agent at a position the log
# has for that agent, and nearly all samples the newest ones of their tick.
logged = {i: set(p.values()) for i, p in poses.items()}
stale = [s["tick"] for s in samples if not matches_log(s, poses)]
bad = [s["tick"] for s in samples if any(tuple(v["p"]) not in logged[int(i)] for i, v in s["agents"].items())]
check(not bad, f"every sample ({len(samples)}) shows each agent at one of its logged positions (not at {bad[:5]})")
check(len(stale) <= len(samples) // 10, f"{len(samples) - len(stale)} of {len(samples)} samples show the newest "
                                        f"poses of their tick (>= 90%; older at ticks {stale[:5]})")
last_tick = max(poses[1])
check(final["tick"] >= last_tick - 2, f"after the flight the page shows tick {final['tick']} (last {last_tick})")
for i in (1, 4, 5, 6, 7):
    first = samples[0]["agents"].get(str(i), {}).get("p") if samples else None
    moved = np.linalg.norm(np.subtract(final["agents"][str(i)]["p"], first)) if first else 0.0
    check(moved > 0.5, f"drone {i} moved {moved:.2f} m on the page (> 0.5 m)")
err = page.evaluate("swarmState.error_m")
check(isinstance(err, float) and 0 <= err < 5, f"formation error shown: {err}")
live_png = page.screenshot(os.path.join(a.out, "live.png"))
screenshot_check(live_png)
page.close()
stop_process(view, "swarm-view (live)", signal.SIGTERM)

da, db = swarm_sweep.log_digest(plain_log), swarm_sweep.log_digest(viewed_log)
flown = {f"SWARM_POSE_{i}" for i in ROLES} | {f"SWARM_{c}_{i}" for c in ("SENSE", "CMD") for i in (1, 4, 5, 6, 7)}
check(flown <= set(da["channels"]), f"the digest covers poses, sensing and commands: {sorted(da['channels'])}")
check(da["log"] == db["log"], f"lockstep log digests equal with and without the view "
                              f"({len(da['channels'])} channels, {da['log'][:12]} / {db['log'][:12]})")

# Log playback: pause, seek, speed.
view = start_view("--log", viewed_log)
page = Page()
page.navigate(f"http://127.0.0.1:{PORT}/")
check(page.wait_for("window.swarmState && swarmState.frames > 0", 30) is True, "log page received frames")
page.evaluate("swarmView.pause()")
for t in (2.0, 7.0):
    page.evaluate(f"swarmView.seek({t})")
    ok = page.wait_for(f"swarmState.status && !swarmState.status.playing && "
                       f"Math.abs(swarmState.t_s - {t}) < 0.05", 10)
    s = json.loads(page.evaluate(STATE))
    check(ok is True and matches_log(s, poses) and len(s["agents"]) == 7,
          f"paused, seek to {t} s: page at {s['t']} s, the log's positions of its tick")
page.evaluate("swarmView.speed(4)")
page.evaluate("swarmView.seek(1.0)")
page.wait_for("Math.abs(swarmState.t_s - 1.0) < 0.05", 10)
page.evaluate("swarmView.play()")
t_play = time.monotonic()
# The server plays on wall time whatever the page does; a page slowed by a
# loaded machine shows it late, so wait for the clock rather than sleep.
reached = page.wait_for("swarmState.t_s > 3.0 && swarmState.status.playing && swarmState.status.speed === 4", 15)
wall = time.monotonic() - t_play
check(reached is True and wall < 2.0 / 4 + 5.0,
      f"playing at 4x: from 1.0 s past 3.0 s of the log in {wall:.2f} s of wall time (0.5 s at 4x, < 5.5 s)")
screenshot_check(page.screenshot(os.path.join(a.out, "log.png")))
page.close()
stop_process(view, "swarm-view (log)", signal.SIGINT)

# swarm-launch --view: the launcher runs the view on the run's own URL and
# stops it with the run; in real time, so that a page slowed by a loaded
# machine still sees the flight. The page is loaded once, when the server
# accepts connections: reloading it every few seconds until it connects
# never let a loaded machine finish loading three.js (1.2 MB).
page = Page()
out = os.path.join(a.out, "launch_view")
launch = subprocess.Popen([f"{a.bin}/swarm-launch", os.path.join(a.src, "config/scenarios/paper_free_space.yaml"),
                           "--mode", "realtime", "--duration", "10", "--view", str(PORT + 1), "--out", out, "--quiet"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
while launch.poll() is None and not port_open(PORT + 1):
    time.sleep(0.1)
connected = None
if launch.poll() is None:
    page.navigate(f"http://127.0.0.1:{PORT + 1}/")
    connected = page.wait_for("window.swarmState && swarmState.connected", 20.0)
check(connected is True, f"the launcher's page connected to /ws while the run flew ({connected})")
seen = page.wait_for("Object.keys(swarmState.agents).length", 30) if connected else None
launch.wait()
check(launch.returncode == 0, f"swarm-launch --view {PORT + 1}: exit {launch.returncode}")
check(seen == 7, f"its page showed {seen} agents during the flight (7)")
page.close()
with open(os.path.join(out, "logs", "view.log")) as f:
    view_log = f.read()
check("swarm-view: stopped" in view_log and not processes_running("swarm.view.main"),
      f"the launcher's swarm-view stopped with the run: {view_log.strip()!r}")

for argv, why in [(["--log", "/nonexistent.lcmlog"], "no such file"),
                  (["--log", os.path.join(a.out, "plain", "metrics.json")], "no SWARM_RUN_INFO"),
                  ([], "one of the arguments"), (["--lcm-url", URL, "--port", "0"], "must be in")]:
    r = subprocess.run([f"{a.bin}/swarm-view", *argv], capture_output=True, text=True, timeout=30)
    check(r.returncode == 2 and why in r.stderr, f"swarm-view {' '.join(argv)}: exit {r.returncode}, {why!r}")
print(f"test took {time.monotonic() - t_start:.1f} s")
finish()
