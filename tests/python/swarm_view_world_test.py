"""swarm-view draws the world the simulator raycasts, the range hits in it
and a drone in failsafe (Debian's headless Chromium, from the page itself):
a short lockstep flight of the paper's formation beside a seeded forest
(tests/python/worlds/view_forest_world.yaml: the trunks exist only in the
run's OctoMap, the YAML has no shape to draw), with swarm-view live, and follower 7's process killed at t = 8 s (agent_killed_at.py: its drone
then has no commands and goes failsafe).
  - live and from the log, the page draws the run's world.bt: as many boxes
    as `swarm-world world.bt --export-boxes -` gives, over the same extent;
  - from the log, at a time a follower flies beside the trunks, the page
    draws range beams whose hits lie on those boxes (within a voxel);
  - the killed follower is drawn in the failsafe colour, live and in the log;
  - the screenshot shows the trunks (obstacle colour) and the failsafe drone;
  - a corrupt .bt (--world) is a clear error on the page, the drones are
    still drawn; without the run's .bt the view falls back to the world YAML
    and says so."""
import json
import os
import signal
import subprocess
import time

import numpy as np
from PIL import Image

from headless_chromium import Page
from run_support import args, check, finish, stop_process

a = args()
SCENARIO = os.path.join(a.src, "tests/python/worlds/view_forest.yaml")
URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"
DURATION_S, STOP_S, VICTIM = 14, 8.0, 7
PORT = 8775
FAILSAFE_HEX = "ff3cf0"  # view.js FAILSAFE_COLOR
t_start = time.monotonic()


def exported_boxes(bt):
    r = subprocess.run([f"{a.bin}/swarm-world", bt, "--export-boxes", "-"], capture_output=True, text=True)
    check(r.returncode == 0, f"swarm-world {bt} --export-boxes -: exit {r.returncode} {r.stderr.strip()}")
    return json.loads(r.stdout)


def check_world(page, what, bt, boxes):
    w = page.wait_for("swarmState.world", 20)
    check(w is not None and w["source"] == "octomap" and w["path"] == bt,
          f"{what}: obstacles from the run's OctoMap {bt}: {w and {k: w[k] for k in ('source', 'path', 'error')}}")
    if not w:
        return
    check(w["boxes"] == len(boxes["boxes"]) > 0, f"{what}: {w['boxes']} boxes drawn = {len(boxes['boxes'])} exported")
    ref = boxes["bounds_W"]
    near = w["bounds"] and all(abs(x - y) < 1e-4 for k in ("min", "max") for x, y in zip(w["bounds"][k], ref[k]))
    check(bool(near), f"{what}: drawn extent {w['bounds']} = the export's {ref}")


def on_a_box(p, boxes, tol_m):
    return any(all(b[i] - tol_m <= p[i] <= b[i + 3] + tol_m for i in range(3)) for b in boxes)


def screenshot_pixels(path):
    """(obstacle-grey, magenta) pixels below the head-up display (whose legend
    has the colours too); lit surfaces vary in brightness, not in hue."""
    img = np.asarray(Image.open(path).convert("RGB")).astype(int)[200:]
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    grey_brown = (r - b > 6) & (r - b < 40) & (r > 50) & (r < 200) & (np.abs(g - (r + b) / 2) < 12)
    magenta = (r > 120) & (b > 100) & (g < 0.55 * np.minimum(r, b))
    return int(grey_brown.sum()), int(magenta.sum())


def start_view(port, *extra):
    """swarm-view, once it serves; its obstacles line (a log's world is read
    before the server starts; live, when the run begins) in .obstacles_line."""
    view = subprocess.Popen([f"{a.bin}/swarm-view", "--port", str(port), *extra], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    view.obstacles_line = ""
    line = view.stdout.readline()
    if line.startswith("swarm-view: obstacles: "):
        view.obstacles_line, line = line, view.stdout.readline()
    check(line.startswith(f"swarm-view: http://127.0.0.1:{port}/"), f"swarm-view {' '.join(extra)}: "
                                                                      f"{(view.obstacles_line + line).strip()!r}")
    return view


# Live: the view and its page attached before the flight starts (a lockstep
# flight can be over before a view started with it is up on a loaded machine;
# swarm_view_browser covers swarm-launch --view).
view = start_view(PORT, "--lcm-url", URL)
page = Page()
page.navigate(f"http://127.0.0.1:{PORT}/")
check(page.wait_for("window.swarmState && swarmState.connected", 20) is True, "live page connected to /ws")
out = os.path.join(a.out, "flight")
launch = subprocess.Popen([f"{a.bin}/swarm-launch", SCENARIO, "--mode", "lockstep", "--duration", str(DURATION_S),
                           "--lcm-url", URL, "--no-restart", "--out", out, "--quiet",
                           "--agent-cmd", f"{VICTIM}={a.bin}/swarm-python {a.src}/tests/python/agent_killed_at.py "
                                          f"{STOP_S} {a.bin}/swarm-agent"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
text, _ = launch.communicate(timeout=300)
check(launch.returncode == 0, f"flight: swarm-launch exit {launch.returncode} {text.strip()[-300:]!r}")
bt = os.path.join(os.path.abspath(out), "world.bt")
boxes = exported_boxes(bt)
check_world(page, "live", bt, boxes)
# After the run the page keeps its last frame: follower 7 landed (failsafe).
live_fs = page.wait_for(f"(a => a && a.failsafe && a.color)(swarmState.agents[{VICTIM}])", 30)
check(live_fs == FAILSAFE_HEX, f"live: follower {VICTIM} drawn failsafe (colour {live_fs}, {FAILSAFE_HEX})")
page.close()
stop_process(view, "live view")

# The log, played by a view of its own: deterministic times to look at.
log = os.path.join(out, "swarm.lcmlog")
view = start_view(PORT + 1, "--log", log)
page = Page()
page.navigate(f"http://127.0.0.1:{PORT + 1}/")
check(page.wait_for("window.swarmState && swarmState.frames > 0", 30) is True, "log page received frames")
check_world(page, "log", bt, boxes)
page.evaluate("swarmView.pause()")
# Hits on the trunks: followers 4 and 6 fly on the forest's side (y ~ +1.2).
best = (0, None, [])
for t in np.arange(9.0, DURATION_S, 0.5):
    page.evaluate(f"swarmView.seek({t})")
    page.wait_for(f"Math.abs(swarmState.t_s - {t}) < 0.05", 10)
    s = page.evaluate("({hits: swarmState.hits, beams: swarmState.beams, points: swarmState.hitPoints})")
    if s["hits"] > best[0]:
        best = (s["hits"], t, s["points"])
n, t_hits, points = best
res = boxes["resolution_m"]
on = [p for p in points if on_a_box(p, boxes["boxes"], res)]
check(n >= 3, f"range beams with hits drawn beside the forest: {n} hits at t = {t_hits} s (>= 3)")
check(n > 0 and len(on) == n, f"every drawn hit lies on an OctoMap box (within {res} m): {len(on)} of {n}")
# The failsafe drone (hovering from STOP_S, landing 3 s later) and the
# trunks, in the log and on the screenshot.
page.evaluate(f"swarmView.seek({DURATION_S - 2})")
page.wait_for(f"Math.abs(swarmState.t_s - {DURATION_S - 2}) < 0.05", 10)
agent = page.evaluate(f"swarmState.agents[{VICTIM}]")
check(agent and agent["failsafe"] and agent["color"] == FAILSAFE_HEX,
      f"log at {DURATION_S - 2} s: follower {VICTIM} drawn failsafe ({agent and agent['color']})")
others = page.evaluate("Object.entries(swarmState.agents).filter(([i, a]) => a.failsafe).map(([i]) => Number(i))")
check(others == [VICTIM], f"only follower {VICTIM} is failsafe on the page: {others}")
time.sleep(0.5)  # a few rendered frames at the seeked time
png = page.screenshot(os.path.join(a.out, "view_world.png"))
trunk_px, failsafe_px = screenshot_pixels(png)
check(trunk_px > 3000, f"screenshot shows the trunks: {trunk_px} obstacle-coloured pixels (> 3000)")
check(failsafe_px > 500, f"screenshot shows the failsafe drone: {failsafe_px} magenta pixels (> 500)")
page.close()
stop_process(view, "log view")

# A corrupt .bt: an error on the page, the drones still drawn.
bad = os.path.join(a.out, "corrupt.bt")
with open(bt, "rb") as f, open(bad, "wb") as g:
    g.write(f.read()[:200])
view = start_view(PORT + 2, "--log", log, "--world", bad)
page = Page()
page.navigate(f"http://127.0.0.1:{PORT + 2}/")
ok = page.wait_for("window.swarmState && swarmState.world && Object.keys(swarmState.agents).length", 30)
w = page.evaluate("swarmState.world")
check(ok == 7 and w["boxes"] == 0 and w["source"] == "none" and "cannot draw the run's OctoMap" in (w["error"] or "")
      and bad in w["error"], f"corrupt --world: {ok} agents drawn, error on the page {w['error']!r}")
page.close()
view.send_signal(signal.SIGINT)
_, err = view.communicate(timeout=10)
check(view.returncode == 0 and "corrupt" in err, f"swarm-view with a corrupt .bt: exit {view.returncode}, "
                                                 f"stderr {err.strip()[-200:]!r}")
# No .bt where the run put it nor next to the log: the world YAML's shapes,
# and the page says why (the forest is generated: nothing to draw from it).
os.rename(bt, bt + ".moved")
view = start_view(PORT + 3, "--log", log)
view.send_signal(signal.SIGTERM)
text, err = view.communicate(timeout=10)
check(view.returncode == 0 and "not found" in err and "world.bt" in err
      and "0 shapes from the world YAML" in view.obstacles_line and "view_forest_world.yaml" in view.obstacles_line,
      f"a log without its world.bt: exit {view.returncode}, {view.obstacles_line.strip()!r}, "
      f"stderr {err.strip()[-160:]!r}")
print(f"test took {time.monotonic() - t_start:.1f} s")
finish()
