"""Ctrl-C on a run with the Python follower: swarm-launch stops, the
follower exits cleanly (publish report written, a last status "done"), and
no process is left behind. Which of two clean ends it takes depends on
timing: the simulator, stopped too, announces the end of the run, and the
follower may see that before the launcher's SIGTERM reaches it ("run ended")
or after ("stopped by signal 15"); both are checked to be orderly."""
import os
import signal
import subprocess
import time

from run_support import args, check, finish, follower_cmd, launch_argv, load_json, processes_running
from swarm.log_frames import read_log

a = args()
launcher = subprocess.Popen(launch_argv(a, "paper_free_space.yaml", "--agent-cmd", follower_cmd(a)))
# Interrupt mid-flight: once the follower has been commanding for a while.
deadline = time.monotonic() + 60
flying = False
while time.monotonic() < deadline and launcher.poll() is None and not flying:
    time.sleep(0.5)
    flying = bool(processes_running("python_follower.py")) and os.path.exists(os.path.join(a.out, "swarm.lcmlog")) \
        and os.path.getsize(os.path.join(a.out, "swarm.lcmlog")) > 2_000_000
check(flying, "the flight with the Python follower was under way")
launcher.send_signal(signal.SIGINT)
try:
    rc = launcher.wait(timeout=60)
except subprocess.TimeoutExpired:
    launcher.kill()
    rc = None
check(rc == 130, f"swarm-launch exit {rc} == 130 (interrupted)")
left = processes_running("python_follower.py")
check(not left, f"no python_follower.py left running ({left})")
report = os.path.join(a.out, "published", "agent-4-1.json")
check(os.path.exists(report) and load_json(report)["channels"]["SWARM_CMD_4"]["sent"] > 0,
      "the follower wrote its publish report on the way out")
status = read_log(os.path.join(a.out, "swarm.lcmlog"), channels={"SWARM_STATUS_4"})["SWARM_STATUS_4"]
last = status.iloc[-1]
check(last["state"] == 4 and ("stopped by signal 15" in last["detail"] or "run ended" in last["detail"]),
      f"its last status: state {last['state']} (4: done), '{last['detail']}'")
with open(os.path.join(a.out, "logs", "agent-4.log")) as f:
    log = f.read()
check("Traceback" not in log, "no Python traceback in its log")
finish()
