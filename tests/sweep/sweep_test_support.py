"""What the swarm-sweep system tests share: the repository's paths, failed
checks collected (the test goes on and reports them all), and the command
line every one of them takes (--bin-dir, --out, --duration)."""

import argparse
import os
import shutil
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(REPO, "tools", "swarm-sweep")

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL: " + what, flush=True)
    return cond


def start(default_duration_s=8.0):
    """Parses the command line and makes a fresh --out folder; returns the
    arguments, or None when the test cannot run here (not root: each run
    needs its own network namespace)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--duration", type=float, default=default_duration_s)
    a = ap.parse_args()
    if os.geteuid() != 0:
        print("SKIP: needs root for a network namespace per run")
        return None
    a.t_start = time.monotonic()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    return a


def finish(name, a):
    """Prints the verdict and returns the exit code."""
    print("%s: %s in %.1f s" % (name, "FAILED (%d)" % len(failures) if failures else "passed",
                                time.monotonic() - a.t_start))
    return 1 if failures else 0
