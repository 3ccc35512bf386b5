#!/usr/bin/env python3
"""sample.py WINDOW_S: CPU and context switches per process class (agents,
simulator, logger) over a window, read straight from /proc (one process, fast)."""
import os, sys, time, collections
NAMES = {"swarm-agent", "swarm-sim", "lcm-logger"}
def snap():
    r = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit(): continue
        try:
            comm = open(f"/proc/{pid}/comm").read().strip()
            if comm not in NAMES: continue
            for tid in os.listdir(f"/proc/{pid}/task"):
                st = open(f"/proc/{pid}/task/{tid}/status").read().split("\n")
                v = {l.split(":")[0]: l.split(":")[1].strip() for l in st if ":" in l}
                f = open(f"/proc/{pid}/task/{tid}/stat").read().rsplit(")", 1)[1].split()
                r[(comm, pid, tid)] = (int(v["voluntary_ctxt_switches"]), int(v["nonvoluntary_ctxt_switches"]), int(f[11]), int(f[12]))
        except (FileNotFoundError, ProcessLookupError, KeyError):
            pass
    return r
def cpu():
    return list(map(int, open("/proc/stat").readline().split()[1:]))
w = float(sys.argv[1])
t0 = time.monotonic(); a = snap(); c0 = cpu(); t1 = time.monotonic()
time.sleep(w)
t2 = time.monotonic(); b = snap(); c1 = cpu(); t3 = time.monotonic()
win = (t2 + t3) / 2 - (t0 + t1) / 2
ds = [y - x for x, y in zip(c0, c1)]
hz = os.sysconf("SC_CLK_TCK")
print(f"window {win:.2f} s (snapshots took {t1-t0:.2f} / {t3-t2:.2f} s); machine, % of one core (2 cores = 200%): "
      f"user {ds[0]/win*100/hz:.0f} nice {ds[1]/win*100/hz:.0f} system {ds[2]/win*100/hz:.0f} softirq {ds[6]/win*100/hz:.0f} idle {ds[3]/win*100/hz:.0f}")
agg = collections.defaultdict(lambda: [0, 0, 0, 0, 0, set()])
for k, v in b.items():
    if k not in a: continue
    role = k[0] + (" main" if k[1] == k[2] else " thread")
    g = agg[role]
    for i in range(4): g[i] += v[i] - a[k][i]
    g[4] += 1; g[5].add(k[1])
for role, g in sorted(agg.items()):
    n = len(g[5])
    print(f"{role:20s} x{n:4d}: per process per s: voluntary {g[0]/n/win:7.1f} involuntary {g[1]/n/win:6.1f} "
          f"user {g[2]/n/win*100/hz:5.2f}% sys {g[3]/n/win*100/hz:5.2f}%  (all of them: {(g[2]+g[3])/win*100/hz:.0f}%)")
