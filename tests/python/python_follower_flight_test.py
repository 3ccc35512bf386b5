"""The paper's formation (section 5.1, free space, 40 s) in lockstep with
follower 4 flown by examples/python_follower.py instead of swarm-agent:
it converges (swarm-report's metrics.json) and drone 4's poses and commands
came from the Python process (its status messages and publish report)."""
import os
import subprocess

from run_support import args, check, finish, follower_cmd, launch, launch_argv, load_json
from swarm.log_frames import read_log

a = args()
# Bad --agent-cmd items are refused before any process starts.
for item, why in [("4", "no '='"), ("x=cmd", "is not an agent id"), ("9=cmd", "not in this run"), ("4=", "empty command")]:
    r = subprocess.run(launch_argv(a, "paper_free_space.yaml", "--agent-cmd", item), capture_output=True, text=True)
    check(r.returncode == 1 and why in r.stderr and not os.path.exists(os.path.join(a.out, "swarm.lcmlog")),
          f"--agent-cmd {item!r}: exit {r.returncode}, '{r.stderr.strip()}'")
rc = launch(a, "paper_free_space.yaml", "--agent-cmd", follower_cmd(a))
check(rc == 0, f"swarm-launch exit {rc} (0: run completed, log complete)")
m = load_json(os.path.join(a.out, "metrics.json"))
conv = m.get("convergence_time_s")
check(m["collisions"] == 0, f"collisions {m['collisions']} == 0")
# The paper's error reaches ~0 at ~13 s; swarm-agent's followers form at ~3 s here.
check(conv is not None and conv <= 13.0, f"formed (error under the scenario's 0.2 m for 2 s) at {conv} s <= 13 s")
check(m["formation_error_final_m"] < 0.05, f"final formation error {m['formation_error_final_m']:.4f} m < 0.05 m")
after = m.get("formation_error_max_after_convergence_m")
check(after is not None and after < 0.3, f"max error after forming {after} m < 0.3 m")
check(m["log_audit"]["status"] == "complete", f"log {m['log_audit']['status']}")

# Drone 4 was the Python process: every status on its channel says so, with
# the pid of the process that wrote agent 4's publish report at its exit.
report = load_json(os.path.join(a.out, "published", "agent-4-1.json"))
frames = read_log(os.path.join(a.out, "swarm.lcmlog"))
status4 = frames["SWARM_STATUS_4"]
check(len(status4) > 0 and status4["detail"].str.startswith("python_follower.py").all(),
      f"all {len(status4)} SWARM_STATUS_4 messages come from python_follower.py")
check(set(status4["pid"]) == {report["pid"]}, f"their pid {set(status4['pid'])} is agent 4's {report['pid']}")
check(not frames["SWARM_STATUS_5"]["detail"].str.startswith("python_follower.py").any(),
      "agent 5's statuses do not (swarm-agent)")
ticks = frames["SWARM_TICK"]
running = set(ticks[ticks["running"] == 1]["tick"])
poses4 = frames["SWARM_POSE_4"]
check(set(poses4["tick"]) == running and len(poses4) == len(running),
      f"one SWARM_POSE_4 per tick: {len(poses4)} poses, {len(running)} ticks")
check(report["channels"]["SWARM_POSE_4"]["sent"] == len(poses4) and
      report["channels"]["SWARM_CMD_4"]["sent"] == len(frames["SWARM_CMD_4"]),
      "the Python process published exactly the poses and commands in the log")
finish()
