#!/usr/bin/python3
"""System test of tools/swarm-sweep: real lockstep runs of paper_free_space
(short), each in its own network namespace.

1. Table: a sweep of 2 seeds x 2 repetitions at -j 2 (the two repetitions of
   a seed, identical runs, fly at the same time); runs.csv holds every run
   with the values its metrics.json gives, summary.csv the mean, standard
   deviation and 95% t interval of the 4 runs, results.md the point's row.
2. Isolation: the same seeds flown one after the other give the same log
   digests as the concurrent runs (and identical payload sequences on every
   channel the determinism test compares, read here with a parser of our
   own), and the two seeds differ.
3. Resume: the sequential sweep is interrupted (SIGINT) after its first run;
   started again it flies only the second, and the first run's log is
   untouched. A finished sweep run again flies nothing.

  sweep_test.py --bin-dir BUILD/bin --out DIR [--duration S]
"""

import csv
import json
import math
import os
import signal
import struct
import subprocess
import sys
import time

from sweep_test_support import REPO, SWEEP, check, finish, start
T975 = {1: 12.706204736174705, 3: 3.182446305284263}  # Student t, 97.5% quantile (tables)

def close(a, b, tol=1e-9):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def num(cell):
    return None if cell == "" else float(cell)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def payloads(log_path):
    """Payload sequences per channel, as tests/system's channelPayloads."""
    out = {}
    data = open(log_path, "rb").read()
    pos = 0
    while pos + 28 <= len(data):
        _sync, _ev, _ut, clen, dlen = struct.unpack_from(">IqqII", data, pos)
        pos += 28
        ch = data[pos:pos + clen].decode()
        out.setdefault(ch, []).append(data[pos + clen:pos + clen + dlen])
        pos += clen + dlen
    return out


def compared_channels(p):
    return {c: v for c, v in p.items() if c.startswith("SWARM_") and "STATUS" not in c and
            c not in ("SWARM_TICK", "SWARM_RUN_INFO")}


def write_spec(path, reps, duration):
    # A lockstep barrier that times out (a tick's commands later than 1 s of
    # wall time: a loaded machine) lets the simulator go on without them, and
    # the flight is no longer the same: give it room, the comparison is about
    # isolation, not speed.
    with open(path, "w") as f:
        f.write("sweep:\n  name: test\n  scenario: %s\n  seeds: [1, 2]\n  repetitions: %d\n  duration_s: %g\n"
                "  set:\n    timing.lockstep_timeout_s: 30\n"
                % (os.path.join(REPO, "config/scenarios/paper_free_space.yaml"), reps, duration))


def sweep(spec, out, jobs, bin_dir, wait=True):
    # --retry-late: a log with messages recorded late (a busy machine) has
    # the same flight but fewer ticks in its formation error.
    cmd = [SWEEP, spec, "--out", out, "-j", str(jobs), "--bin-dir", bin_dir, "--no-plots", "--retry-late", "2"]
    if not wait:
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    t0 = time.monotonic()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print("$ %s  (exit %d, %.1f s)\n%s" % (" ".join(cmd), r.returncode, time.monotonic() - t0, r.stdout), flush=True)
    return r


def expected_from_metrics(m, run_dir):
    """The table's columns, computed here from metrics.json on their own."""
    formed = m["convergence_time_s"]
    start = formed if formed is not None else 0.0
    eps = [e for e in m["avoidance"] if e["start_s"] >= start]
    errs = []
    with open(os.path.join(run_dir, "tracking_error.csv")) as f:
        next(f)
        for line in f:
            t, e = line.split(",")[:2]
            if e and float(t) >= start:
                errs.append(float(e))
    return {
        "formed_at_s": formed,
        "peak_error_avoiding_m": max((e["peak_formation_error_m"] for e in eps), default=None),
        "mean_error_formed_m": sum(errs) / len(errs) if errs else None,
        "min_clearance_m": m["min_obstacle_clearance_m"],
        "min_drone_distance_m": m["min_interdrone_distance_m"],
        "collisions": m["collisions"],
        "avoidance_episodes": len(eps),
        "formation_error_final_m": m["formation_error_final_m"],
        "messages_dropped": m["messages_dropped"],
    }


def main():
    a = start()
    if a is None:
        return 77

    # 1. Concurrent: 2 seeds x 2 repetitions at -j 2.
    spec_c = os.path.join(a.out, "concurrent.yaml")
    write_spec(spec_c, 2, a.duration)
    out_c = os.path.join(a.out, "concurrent")
    r = sweep(spec_c, out_c, 2, a.bin_dir)
    check(r.returncode == 0, "concurrent sweep exit 0 (got %d)" % r.returncode)
    rows = read_csv(os.path.join(out_c, "runs.csv"))
    check([x["run"] for x in rows] == ["base/seed-1-rep-1", "base/seed-1-rep-2", "base/seed-2-rep-1",
                                       "base/seed-2-rep-2"], "runs.csv lists the 4 runs in order")
    values = {}
    for row in rows:
        d = os.path.join(out_c, row["dir"])
        check(row["status"] == "ok", "%s ok (%s)" % (row["run"], row["reason"]))
        m = json.load(open(os.path.join(d, "metrics.json")))
        exp = expected_from_metrics(m, d)
        check(exp["formed_at_s"] is not None, "%s formed" % row["run"])
        for k, v in exp.items():
            check(close(num(row[k]), None if v is None else float(v)),
                  "%s %s: table %r, metrics.json %r" % (row["run"], k, row[k], v))
        check(row["never_formed"] == ("1" if exp["formed_at_s"] is None else "0"), "%s never_formed" % row["run"])
        scen = open(os.path.join(d, "scenario.yaml")).read()
        check("seed: %s" % row["seed"] in scen and "duration_s: %g" % a.duration in scen,
              "%s derived scenario sets the seed and duration" % row["run"])
        values[row["run"]] = exp
    summ = read_csv(os.path.join(out_c, "summary.csv"))
    check(len(summ) == 1 and summ[0]["ok"] == "4" and summ[0]["failed"] == "0", "summary: one point, 4 ok")
    for k in ("formed_at_s", "mean_error_formed_m", "min_drone_distance_m", "formation_error_final_m"):
        v = [float(values[x][k]) for x in values]
        mean = sum(v) / 4
        std = math.sqrt(sum((x - mean) ** 2 for x in v) / 3)
        half = T975[3] * std / 2
        s = summ[0]
        check(s[k + "_n"] == "4", "summary %s n" % k)
        check(close(num(s[k + "_mean"]), mean), "summary %s mean %s vs %r" % (k, s[k + "_mean"], mean))
        check(close(num(s[k + "_std"]), std, 1e-7), "summary %s std %s vs %r" % (k, s[k + "_std"], std))
        check(close(num(s[k + "_ci95_lo"]), mean - half, 1e-7) and close(num(s[k + "_ci95_hi"]), mean + half, 1e-7),
              "summary %s 95%% interval" % k)
    md = open(os.path.join(out_c, "results.md")).read()
    check("| base | 4 / 0 |" in md and "## Failed runs\n\nnone" in md, "results.md: the point's row, no failures")

    # 2 + 3. Sequential, interrupted after its first run, then resumed.
    spec_s = os.path.join(a.out, "sequential.yaml")
    write_spec(spec_s, 1, a.duration)
    out_s = os.path.join(a.out, "sequential")
    p = sweep(spec_s, out_s, 1, a.bin_dir, wait=False)
    first = os.path.join(out_s, "runs", "base", "seed-1")
    deadline = time.monotonic() + 120
    while not os.path.exists(os.path.join(first, "sweep_run.json")) and time.monotonic() < deadline \
            and p.poll() is None:
        time.sleep(0.1)
    p.send_signal(signal.SIGINT)
    text = p.communicate(timeout=60)[0]
    print("$ (interrupted after the first run)\n" + text, flush=True)
    check(p.returncode == 130, "interrupted sweep exits 130 (got %s)" % p.returncode)
    check(not os.path.exists(os.path.join(out_s, "runs", "base", "seed-2", "sweep_run.json")),
          "the interrupted second run has no record")
    check("not run" in open(os.path.join(out_s, "runs.csv")).read(), "runs.csv of the interrupted sweep lists the "
                                                                       "run not flown")
    mtime = os.stat(os.path.join(first, "swarm.lcmlog")).st_mtime_ns
    r = sweep(spec_s, out_s, 1, a.bin_dir)
    check(r.returncode == 0, "resumed sweep exit 0")
    check("(1 flown now, 1 kept from before)" in r.stdout, "resumed sweep flies only the second run")
    check(os.stat(os.path.join(first, "swarm.lcmlog")).st_mtime_ns == mtime, "the first run was not flown again")
    r = sweep(spec_c, out_c, 2, a.bin_dir)
    check(r.returncode == 0 and "(0 flown now, 4 kept from before)" in r.stdout, "a finished sweep flies nothing")

    digests = {}
    for base, out in (("concurrent", out_c), ("sequential", out_s)):
        for row in read_csv(os.path.join(out, "runs.csv")):
            digests[base + ":" + row["run"]] = row["log_digest"]
    for s in (1, 2):
        seq = digests["sequential:base/seed-%d" % s]
        check(len(seq) == 64, "seed %d has a digest" % s)
        for rep in (1, 2):
            check(digests["concurrent:base/seed-%d-rep-%d" % (s, rep)] == seq,
                  "seed %d rep %d concurrent digest == sequential" % (s, rep))
    check(digests["sequential:base/seed-1"] != digests["sequential:base/seed-2"], "the two seeds differ")
    seq_rows = {x["seed"]: x for x in read_csv(os.path.join(out_s, "runs.csv"))}
    for row in rows:
        seq = seq_rows[row["seed"]]
        if row["late_messages"] != "0" or seq["late_messages"] != "0":
            print("NOTE: %s or its sequential run still has late messages: metrics not compared" % row["run"])
            continue
        check(all(row[k] == seq[k] for k in values[row["run"]]), "%s metrics equal the sequential run's" % row["run"])
    pc = compared_channels(payloads(os.path.join(out_c, "runs/base/seed-1-rep-2/swarm.lcmlog")))
    ps = compared_channels(payloads(os.path.join(out_s, "runs/base/seed-1/swarm.lcmlog")))
    check(sorted(pc) == sorted(ps) and len(pc) >= 7 + 5 + 5 + 1, "same compared channels (%d)" % len(pc))
    check(all(pc[c] == ps.get(c) for c in pc), "every compared channel's payloads identical")

    return finish("sweep_test", a)


if __name__ == "__main__":
    sys.exit(main())
