"""tools/swarm-spy (lcm-spy with the project's types, Java 17) on a virtual
display (Xvfb) during a short real-time flight: it starts, finds every
message type of lcmtypes/ in build/lcmtypes/swarmmsg.jar, keeps running, and
its window fills with the run's channels (the screenshot taken during the
flight differs from the empty one before it, in ffmpeg's x11grab)."""
import glob
import os
import re
import subprocess
import time

import numpy as np
from PIL import Image

from run_support import args, check, finish

a = args()
URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"
SIZE = "800x600"


def screenshot(display, path):
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "x11grab", "-video_size", SIZE, "-i", display,
                    "-frames:v", "1", path], check=True, timeout=30)
    return np.asarray(Image.open(path).convert("L")).astype(int)


# Xvfb picks a free display itself (-displayfd): tests may run in parallel.
# -noreset: without it, when its last client leaves Xvfb resets and writes
# the display number to that (closed) pipe again, and dies of SIGPIPE.
read_fd, write_fd = os.pipe()
xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-noreset", "-screen", "0", f"{SIZE}x24", "-nolisten", "tcp"],
                        pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=open(os.path.join(a.out, "xvfb.log"), "w"))
os.close(write_fd)
display = ":"
while not display.endswith("\n"):  # Xvfb may write the number and the newline apart
    chunk = os.read(read_fd, 16).decode()
    if not chunk:
        break
    display += chunk
display = display.strip()  # read_fd stays open: Xvfb dies when it cannot write to it
check(display != ":", f"Xvfb on display {display}")
env = dict(os.environ, DISPLAY=display)
spy_out = os.path.join(a.out, "spy.log")
with open(spy_out, "w") as log:
    spy = subprocess.Popen([os.path.join(a.src, "tools", "swarm-spy"), "-l", URL], env=env, stdout=log,
                           stderr=subprocess.STDOUT, cwd=a.src)
expected = len(glob.glob(os.path.join(a.src, "lcmtypes", "*.lcm")))
found = None
deadline = time.monotonic() + 30
while found is None and time.monotonic() < deadline and spy.poll() is None:
    m = re.search(r"Found (\d+) LCM types", open(spy_out).read())
    found = int(m.group(1)) if m else None
    time.sleep(0.2)
check(found == expected, f"lcm-spy found {found} message types in swarmmsg.jar ({expected} in lcmtypes/)")
time.sleep(2.0)  # the window is drawn
empty = screenshot(display, os.path.join(a.out, "spy_empty.png"))
flight = subprocess.Popen([f"{a.bin}/swarm-launch", os.path.join(a.src, "config/scenarios/paper_free_space.yaml"),
                           "--mode", "realtime", "--duration", "8", "--lcm-url", URL, "--out",
                           os.path.join(a.out, "run"), "--quiet", "--no-report"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(6.0)
during = screenshot(display, os.path.join(a.out, "spy.png"))
flight.wait(timeout=120)
check(flight.returncode == 0, f"the flight: swarm-launch exit {flight.returncode}")
changed = int((np.abs(during - empty) > 40).sum())
check(changed > 5000, f"lcm-spy's window filled with the run's channels: {changed} pixels changed (> 5000)")
check(spy.poll() is None, f"lcm-spy still running after the flight ({open(spy_out).read()[-300:]!r})")
spy.terminate()
spy.wait(timeout=10)
xvfb.terminate()
xvfb.wait(timeout=10)
finish()
