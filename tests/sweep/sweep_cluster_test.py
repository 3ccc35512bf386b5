#!/usr/bin/python3
"""System test of tools/swarm-sweep --cluster: a local Dask cluster (one
scheduler, two worker processes of one thread each, on 127.0.0.1) flies the
same small sweep as the local pool (-j 2), and the tables are the same:
every run's status, metrics and log digest in runs.csv, and summary.csv.

Wall times and folders differ by nature and are not compared. A run whose log
has messages recorded late (the logger fell behind: swarm-report then leaves
ticks out of the formation error) is flown again (--retry-late 2), so that
both tables measure complete logs; if one still has late messages its error
columns are not compared and the test says so (its digest still is).

  sweep_cluster_test.py --bin-dir BUILD/bin --out DIR [--duration S]
"""

import csv
import os
import signal
import subprocess
import sys
import time

from sweep_test_support import REPO, SWEEP, check, finish, start
SAMPLED = ("mean_error_formed_m", "formed_at_s", "peak_error_avoiding_m", "recovery_s", "formation_error_final_m",
           "formation_error_samples", "late_messages", "never_formed", "never_recovered", "min_drone_distance_m",
           "min_clearance_m", "avoidance_episodes")
NOT_COMPARED = ("wall_s", "dir")

def sweep(args, out, extra):
    cmd = [SWEEP, args.spec, "--out", out, "--bin-dir", args.bin_dir, "--no-plots", "--retry-late", "2"] + extra
    t0 = time.monotonic()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    print("$ %s  (exit %d, %.1f s)\n%s" % (" ".join(cmd), r.returncode, time.monotonic() - t0, r.stdout), flush=True)
    return r


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    a = start()
    if a is None:
        return 77
    a.spec = os.path.join(a.out, "sweep.yaml")
    with open(a.spec, "w") as f:
        f.write("sweep:\n  name: cluster_test\n  scenario: %s\n  seeds: [1, 2, 3]\n  duration_s: %g\n"
                % (os.path.join(REPO, "config/scenarios/paper_free_space.yaml"), a.duration))

    procs = []
    sched_file = os.path.join(a.out, "scheduler.json")
    try:
        # Debian's dask (this interpreter's), not whatever `dask` PATH finds first.
        procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler",
                                       "--scheduler-file", sched_file, "--host", "127.0.0.1", "--port", "0",
                                       "--no-dashboard"],
                                      stdout=open(os.path.join(a.out, "scheduler.log"), "w"),
                                      stderr=subprocess.STDOUT, start_new_session=True))
        deadline = time.monotonic() + 30
        while not os.path.exists(sched_file) and time.monotonic() < deadline:
            time.sleep(0.1)
        if not check(os.path.exists(sched_file), "the scheduler wrote its file"):
            return 1
        for i in (1, 2):
            procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker",
                                           "--scheduler-file", sched_file, "--nthreads", "1",
                                           "--no-dashboard", "--name", "worker-%d" % i,
                                           "--local-directory", os.path.join(a.out, "worker-%d" % i)],
                                          stdout=open(os.path.join(a.out, "worker-%d.log" % i), "w"),
                                          stderr=subprocess.STDOUT, start_new_session=True))
        from distributed import Client
        with Client(scheduler_file=sched_file, timeout=30) as c:  # both workers in before the sweep
            c.wait_for_workers(2, timeout=60)
        r = sweep(a, os.path.join(a.out, "cluster"), ["--cluster", sched_file])
        check(r.returncode == 0, "cluster sweep exit 0")
        check("2 workers, 2 threads" in r.stdout, "the sweep saw the two workers")
    finally:
        for p in reversed(procs):
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
    r = sweep(a, os.path.join(a.out, "local"), ["-j", "2"])
    check(r.returncode == 0, "local sweep exit 0")

    cl, lo = rows(os.path.join(a.out, "cluster", "runs.csv")), rows(os.path.join(a.out, "local", "runs.csv"))
    check([x["run"] for x in cl] == [x["run"] for x in lo] and len(cl) == 3, "the same 3 runs")
    complete = True
    for c, l in zip(cl, lo):
        check(c["status"] == "ok" and l["status"] == "ok", "%s ok in both" % c["run"])
        check(len(c["log_digest"]) == 64 and c["log_digest"] == l["log_digest"], "%s same log digest" % c["run"])
        late = c["late_messages"] != "0" or l["late_messages"] != "0"
        if late:
            complete = False
            print("NOTE: %s has late messages (cluster %s, local %s) after 2 re-flights: its error columns are "
                  "not compared" % (c["run"], c["late_messages"], l["late_messages"]))
        for k in c:
            if k in NOT_COMPARED or (late and k in SAMPLED):
                continue
            check(c[k] == l[k], "%s %s: cluster %r, local %r" % (c["run"], k, c[k], l[k]))
    if complete:
        sc, sl = rows(os.path.join(a.out, "cluster", "summary.csv")), rows(os.path.join(a.out, "local",
                                                                                          "summary.csv"))
        check(sc == sl, "summary.csv identical")
    cluster_dir = os.path.join(a.out, "cluster", "runs", "base", "seed-1")
    check(os.path.isfile(os.path.join(cluster_dir, "metrics.json")) and
          not os.path.exists(os.path.join(cluster_dir, "swarm.lcmlog")),
          "results came back (metrics, CSVs), the log stayed on the worker")
    return finish("sweep_cluster_test", a)


if __name__ == "__main__":
    sys.exit(main())
