"""An agent process killed at a set simulated time, for tests of a drone
left without commands (it goes failsafe: hover, then land). Run as
swarm-launch's --agent-cmd ID="swarm-python agent_killed_at.py T_S AGENT_EXE":
it runs AGENT_EXE with the launcher's arguments, reads SWARM_TICK on the
run's --lcm-url, and kills the agent (SIGKILL) at the first tick at or past
T_S. In lockstep the simulator waits for the agent's answer to each tick, so
the kill lands within a few ticks of T_S however loaded the machine is (a
kill from the test, by wall time, would land anywhere in a fast run).
Forwards SIGTERM/SIGINT (the launcher's stop) to the agent; exits with its status."""
import os
import signal
import subprocess
import sys

import lcm

import swarmmsg

if len(sys.argv) < 3:
    sys.exit("usage: agent_killed_at.py T_S AGENT_EXE [agent arguments ...]")
kill_utime = int(float(sys.argv[1]) * 1e6)
exe, argv = sys.argv[2], sys.argv[3:]
if "--lcm-url" not in argv[:-1]:
    sys.exit("agent_killed_at.py: the launcher passed no --lcm-url")
bus = lcm.LCM(argv[argv.index("--lcm-url") + 1])
agent = subprocess.Popen([exe, *argv])
stop = []
for sig in (signal.SIGTERM, signal.SIGINT):
    signal.signal(sig, lambda s, _: (stop.append(s), agent.send_signal(s)))


def on_tick(channel, data):
    tick = swarmmsg.sim_tick_t.decode(data)
    if tick.running and tick.utime >= kill_utime and agent.poll() is None:
        agent.kill()
        print(f"agent_killed_at.py: killed {os.path.basename(exe)} (pid {agent.pid}) at tick {tick.tick}, "
              f"t = {tick.utime * 1e-6:.2f} s", flush=True)


bus.subscribe("SWARM_TICK", on_tick)
while agent.poll() is None and not stop:
    bus.handle_timeout(50)
sys.exit(0 if agent.wait() == -signal.SIGKILL else agent.returncode)
