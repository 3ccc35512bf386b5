"""What the Python system tests share: command-line paths, running
swarm-launch, and failing with a message that says what was measured."""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys

FAILURES = []


def check(ok, what):
    """Records a failed expectation (all are reported, not just the first)."""
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAILURES.append(what)


def finish():
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed", file=sys.stderr)
        sys.exit(1)
    print("all checks passed")


def args():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True, help="build/bin")
    p.add_argument("--src", required=True, help="the repository")
    p.add_argument("--out", required=True, help="scratch folder for the run (emptied first)")
    a = p.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    return a


def stop_process(proc, what, sig=signal.SIGTERM):
    """Sends `sig` to `proc`, waits up to 10 s (then kills it) and checks that it exited 0."""
    proc.send_signal(sig)
    try:
        rc = proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        rc = "none (killed after 10 s)"
    check(rc == 0, f"{what} exit {rc} on {signal.Signals(sig).name}")


def follower_cmd(a):
    return f"4={a.bin}/swarm-python {a.src}/examples/python_follower.py"


def launch_argv(a, scenario, *extra):
    return [f"{a.bin}/swarm-launch", os.path.join(a.src, "config/scenarios", scenario), "--mode", "lockstep",
            "--out", a.out, "--quiet", *extra]


def launch(a, scenario, *extra):
    r = subprocess.run(launch_argv(a, scenario, *extra), capture_output=True, text=True)
    print(r.stdout[-2000:], r.stderr[-2000:], sep="\n")
    return r.returncode


def load_json(path):
    with open(path) as f:
        return json.load(f)


def processes_running(word):
    """Pids whose command line contains `word` (tests run in their own PID namespace)."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if word.encode() in f.read() and int(pid) != os.getpid():
                    found.append(int(pid))
        except OSError:
            pass
    return found
