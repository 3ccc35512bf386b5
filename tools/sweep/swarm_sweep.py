"""swarm-sweep: one scenario over seeds and parameter axes, on one machine.

Reads a sweep file (tools/sweep/README.md), writes one derived scenario per
run into the run's folder (the base scenario with the run's keys set, its
file paths made absolute), flies each run through the real system
(swarm-launch: stock lcm-logger, swarm-sim, one swarm-agent per agent, over
LCM) in its own network namespace (tests/netns_run.sh) so that concurrent
runs never hear each other, measures it with swarm-report (no plots), and
writes DIR/runs.csv, DIR/summary.csv and DIR/results.md: every run's metrics,
and per point of the grid the mean, standard deviation and 95% interval
(Student t) of each metric over its seeds and repetitions. Failed runs are
listed with their reason. Plots of each metric against each axis go to
DIR/plots/ (gnuplot) unless --no-plots.

Resumable: a run whose record (sweep_run.json) matches its inputs is never
flown again; a run whose flight finished but whose report did not is only
re-reported. Exit codes: 0 every run ok, 1 some runs failed, 2 bad sweep
file or usage, 130 interrupted (the runs done so far are kept and tabled).
"""

import argparse
import copy
import csv
import hashlib
import json
import ctypes
import fcntl
import math
import mmap
import os
import shutil
import signal
import struct
import subprocess
import sys
import threading
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
NETNS_RUN = os.path.join(REPO, "tests", "netns_run.sh")

RECORD = "sweep_run.json"        # a run's result; written last, atomically
LAUNCH_EXIT = "launch_exit.json"  # swarm-launch's exit code, written when it returns
RECORD_SCHEMA = "swarm-sweep-run/1"

# Keys of a scenario that name files, relative to the scenario file.
PATH_KEYS = ("formation", "world", "airframe", "security.auth_key_file")

# Launcher exit codes (README, "Run a scenario").
LAUNCH_EXIT_REASONS = {
    2: "invalid scenario",
    3: "simulator died",
    4: "agent died",
    5: "logger failed",
    6: "report failed",
    130: "interrupted",
}


class SpecError(Exception):
    pass


# ---------------------------------------------------------------------------
# Statistics: Student t quantile without scipy.

def _betacf(a, b, x):
    """Continued fraction of the incomplete beta function (Lentz)."""
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = 1.0 / (d if abs(d) > tiny else tiny)
        c = 1.0 + aa / c
        c = c if abs(c) > tiny else tiny
        de = d * c
        h *= de
        if abs(de - 1.0) < 1e-15:
            break
    return h


def _betai(a, b, x):
    """Regularised incomplete beta I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    lbt = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log(1.0 - x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(lbt) * _betacf(a, b, x) / a
    return 1.0 - math.exp(lbt) * _betacf(b, a, 1.0 - x) / b


def t_cdf(t, df):
    x = df / (df + t * t)
    tail = 0.5 * _betai(df / 2.0, 0.5, x)
    return 1.0 - tail if t >= 0 else tail


def t_quantile(p, df):
    """Quantile of Student's t with df degrees of freedom (bisection on the CDF)."""
    lo, hi = -1e4, 1e4
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def describe(values):
    """n, mean, sample std, 95% t interval of a list of numbers (None where undefined)."""
    v = [float(x) for x in values if x is not None]
    n = len(v)
    out = {"n": n, "mean": None, "std": None, "ci95_lo": None, "ci95_hi": None}
    if n == 0:
        return out
    mean = sum(v) / n
    out["mean"] = mean
    if n >= 2:
        var = sum((x - mean) ** 2 for x in v) / (n - 1)
        std = math.sqrt(var)
        half = t_quantile(0.975, n - 1) * std / math.sqrt(n)
        out.update(std=std, ci95_lo=mean - half, ci95_hi=mean + half)
    return out


# ---------------------------------------------------------------------------
# Log digests: the determinism test's comparison (tests/system/launch_test.cpp,
# LockstepRunsAreDeterministic), as one SHA-256 per channel.

def digest_channel_included(channel):
    # Status and tick messages carry wall-clock times and timing statistics;
    # run info names the run folder; "#!" channels are LCM's own (mpudpm).
    return (channel.startswith("SWARM_") and "STATUS" not in channel and channel != "SWARM_TICK"
            and channel != "SWARM_RUN_INFO")


def log_digest(path):
    """{"log": sha256 over the included channels, "channels": {name: [count, sha256]}}.

    Each channel's digest covers its payloads in log order (each length-prefixed),
    so two runs have equal digests exactly when the determinism test would find
    every compared channel's payload sequence equal."""
    hashes, counts = {}, {}
    with open(path, "rb") as f:
        if os.fstat(f.fileno()).st_size == 0:
            data = b""
        else:
            data = mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ)
    pos, size = 0, len(data)
    while pos + 28 <= size:
        sync, _event, _utime, clen, dlen = struct.unpack_from(">IqqII", data, pos)
        if sync != 0xEDA1DA01:
            raise ValueError("bad sync word at byte %d" % pos)
        pos += 28
        if pos + clen + dlen > size:
            break  # truncated tail: compare what is whole
        channel = bytes(data[pos:pos + clen]).decode("utf-8", "replace")
        payload = data[pos + clen:pos + clen + dlen]
        pos += clen + dlen
        if not digest_channel_included(channel):
            continue
        h = hashes.get(channel)
        if h is None:
            h = hashes[channel] = hashlib.sha256()
            counts[channel] = 0
        h.update(struct.pack(">I", len(payload)))
        h.update(payload)
        counts[channel] += 1
    channels = {c: [counts[c], hashes[c].hexdigest()] for c in sorted(hashes)}
    whole = hashlib.sha256()
    for c, (n, d) in channels.items():
        whole.update(("%s %d %s\n" % (c, n, d)).encode())
    return {"log": whole.hexdigest(), "channels": channels}


# ---------------------------------------------------------------------------
# Metrics of one run, as the README's results table defines them
# (tools/experiments/results_main.cpp).

# (key, header, unit, digits)
METRICS = [
    ("formed_at_s", "formed at", "s", 2),
    ("peak_error_avoiding_m", "peak error avoiding", "m", 3),
    ("recovery_s", "back in shape after", "s", 2),
    ("mean_error_formed_m", "mean error once formed", "m", 4),
    ("min_clearance_m", "min clearance", "m", 3),
    ("min_drone_distance_m", "min drone distance", "m", 3),
    ("collisions", "collisions", "", 2),
    ("avoidance_episodes", "avoidance episodes", "", 2),
    ("formation_error_final_m", "final error", "m", 4),
    # The wings contracting (paper eq. 17, section 3.1): the narrowest span
    # across the direction of flight while avoiding over the formed span, and
    # the ticks in which the reconfiguration term acted.
    ("wing_span_ratio", "narrowest span / formed", "", 2),
    ("reconfiguring_ticks", "eq. 17 ticks", "", 0),
    ("messages_dropped", "messages dropped", "", 1),
    # How complete the measurement is: messages the logger recorded more than
    # swarm-report's window late (a busy machine) leave their ticks out of the
    # formation error, so the error metrics of such a run rest on fewer samples
    # even when its flight is bit for bit another's (equal log digests).
    ("late_messages", "late in log", "", 1),
    ("formation_error_samples", "error samples", "", 1),
    # A lockstep barrier that timed out (a process starved for longer than
    # timing.lockstep_timeout_s of wall time) let a tick go on without some
    # process's answer: that flight depended on the machine's load.
    ("barrier_timeouts", "barrier timeouts", "", 1),
]
# Run-quality columns: in runs.csv and every run's row, not in the per-point table.
QUALITY = ("messages_dropped", "late_messages", "formation_error_samples", "barrier_timeouts")
FLAGS = ["never_formed", "never_recovered"]


def mean_error_after(csv_path, from_s):
    """Mean formation error in tracking_error.csv over t >= from_s; None without rows."""
    total, n = 0.0, 0
    try:
        with open(csv_path) as f:
            next(f, None)
            for line in f:
                parts = line.rstrip("\n").split(",")
                if len(parts) < 2 or parts[1] == "":
                    continue
                if float(parts[0]) < from_s:
                    continue
                total += float(parts[1])
                n += 1
    except OSError:
        return None
    return total / n if n else None


def span_ratio(metrics):
    """Narrowest wing span while avoiding over the formed span; None where either is missing."""
    low, formed = metrics.get("wing_span_min_avoiding_m"), metrics.get("wing_span_formed_m")
    if not isinstance(low, (int, float)) or not isinstance(formed, (int, float)) or formed <= 0:
        return None
    return low / formed


def run_metrics(metrics, run_dir):
    """The table's metrics from a run's metrics.json (and its tracking_error.csv)."""
    formed = metrics.get("convergence_time_s")
    start = formed if isinstance(formed, (int, float)) else 0.0
    peak, recovery, never_recovered, episodes = None, None, False, 0
    for ep in metrics.get("avoidance") or []:
        if ep.get("start_s", 0.0) < start:
            continue  # the take-off, where drones also push apart, is the formed-at column
        episodes += 1
        p = ep.get("peak_formation_error_m")
        if p is not None and (peak is None or p > peak):
            peak = p
        r = ep.get("recovery_time_s")
        if r is None:
            never_recovered = True
        elif recovery is None or r > recovery:
            recovery = r
    return {
        "formed_at_s": formed,
        "peak_error_avoiding_m": peak,
        "recovery_s": None if never_recovered else recovery,
        "mean_error_formed_m": mean_error_after(os.path.join(run_dir, "tracking_error.csv"), start),
        "min_clearance_m": metrics.get("min_obstacle_clearance_m"),
        "min_drone_distance_m": metrics.get("min_interdrone_distance_m"),
        "collisions": metrics.get("collisions"),
        "avoidance_episodes": episodes,
        "formation_error_final_m": metrics.get("formation_error_final_m"),
        "wing_span_ratio": span_ratio(metrics),
        "reconfiguring_ticks": metrics.get("reconfiguring_ticks"),
        "messages_dropped": metrics.get("messages_dropped"),
        "late_messages": (metrics.get("decode") or {}).get("late_messages"),
        "formation_error_samples": metrics.get("formation_error_samples"),
        "barrier_timeouts": metrics.get("barrier_timeouts"),
        "never_formed": formed is None,
        "never_recovered": never_recovered,
    }


def load_metrics_json(path):
    """metrics.json if present and complete (parses, swarm-report schema), else None."""
    try:
        with open(path) as f:
            m = json.load(f)
    except (OSError, ValueError):
        return None
    if not isinstance(m, dict) or not str(m.get("schema", "")).startswith("swarm-report/"):
        return None
    return m


# ---------------------------------------------------------------------------
# Sweep file.

SWEEP_KEYS = {"name", "description", "scenario", "seeds", "repetitions", "mode", "duration_s", "agents", "set",
              "axes", "timeout_s", "launch_args"}


def _fail(path, key, reason):
    raise SpecError("%s: %s: %s" % (path, key, reason))


def _int_list(path, key, v):
    if isinstance(v, bool):
        _fail(path, key, "expected a list of integers, {from, to} or a count")
    if isinstance(v, int):
        if v < 1:
            _fail(path, key, "a count must be >= 1")
        return list(range(1, v + 1))
    if isinstance(v, dict):
        extra = set(v) - {"from", "to"}
        if extra or not {"from", "to"} <= set(v):
            _fail(path, key, "expected {from: A, to: B}")
        a, b = v["from"], v["to"]
        if not (isinstance(a, int) and isinstance(b, int)) or b < a:
            _fail(path, key, "from and to must be integers with from <= to")
        return list(range(a, b + 1))
    if isinstance(v, list) and v and all(isinstance(x, int) and not isinstance(x, bool) for x in v):
        if len(set(v)) != len(v):
            _fail(path, key, "repeated seed")
        return list(v)
    _fail(path, key, "expected a list of integers, {from, to} or a count")


def _axis_values(path, key, v):
    if isinstance(v, list):
        if not v:
            _fail(path, key, "an axis needs at least one value")
        return list(v)
    if isinstance(v, dict):
        extra = set(v) - {"from", "to", "step"}
        if extra or not {"from", "to", "step"} <= set(v):
            _fail(path, key, "expected a list of values or {from, to, step}")
        a, b, s = v["from"], v["to"], v["step"]
        if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in (a, b, s)) or s <= 0 or b < a:
            _fail(path, key, "from, to, step must be numbers with step > 0 and from <= to")
        n = int(math.floor((b - a) / s + 1e-9)) + 1
        ints = all(isinstance(x, int) for x in (a, b, s))
        return [a + i * s if ints else round(a + i * s, 12) for i in range(n)]
    _fail(path, key, "expected a list of values or {from, to, step}")


def load_spec(path):
    """The sweep plan: base scenarios, grid points, runs."""
    path = os.path.abspath(path)
    try:
        with open(path) as f:
            root = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise SpecError("%s: %s" % (path, e))
    if not isinstance(root, dict) or set(root) != {"sweep"} or not isinstance(root["sweep"], dict):
        _fail(path, "(top)", "expected one top-level key 'sweep' holding a mapping")
    s = root["sweep"]
    unknown = set(s) - SWEEP_KEYS
    if unknown:
        _fail(path, "sweep." + sorted(unknown)[0], "unknown key (known: %s)" % ", ".join(sorted(SWEEP_KEYS)))
    sdir = os.path.dirname(path)
    spec = {"file": path, "name": s.get("name") or os.path.splitext(os.path.basename(path))[0],
            "description": s.get("description", "")}
    axes = s.get("axes") or {}
    if not isinstance(axes, dict):
        _fail(path, "sweep.axes", "expected a mapping of key -> values")
    spec["axes"] = []
    for key, v in axes.items():
        key = str(key)
        if key.startswith("scenario.") and key != "scenario":
            key = key[len("scenario."):]
        if key in ("seed", "mode", "duration_s") and key in s:
            _fail(path, "sweep.axes." + key, "also set as sweep.%s" % key)
        vals = _axis_values(path, "sweep.axes." + key, v)
        if key == "scenario":
            vals = [_scenario_path(path, sdir, x) for x in vals]
        elif key == "agents":
            if not all(isinstance(x, int) and not isinstance(x, bool) and x > 0 for x in vals):
                _fail(path, "sweep.axes.agents", "agent counts must be positive integers")
        spec["axes"].append((key, vals))
    axis_names = [k for k, _ in spec["axes"]]
    if "scenario" in axis_names:
        if "scenario" in s:
            _fail(path, "sweep.scenario", "also given as an axis")
    else:
        if "scenario" not in s:
            _fail(path, "sweep.scenario", "missing (the base scenario file, relative to this file)")
        spec["scenario"] = _scenario_path(path, sdir, s["scenario"])
    spec["seeds"] = _int_list(path, "sweep.seeds", s["seeds"]) if "seeds" in s else [None]
    if "seed" in axis_names and "seeds" in s:
        _fail(path, "sweep.seeds", "seed is also an axis")
    reps = s.get("repetitions", 1)
    if not isinstance(reps, int) or isinstance(reps, bool) or reps < 1:
        _fail(path, "sweep.repetitions", "expected an integer >= 1")
    spec["repetitions"] = reps
    mode = s.get("mode", "lockstep")
    if mode not in ("lockstep", "realtime"):
        _fail(path, "sweep.mode", "expected lockstep or realtime")
    spec["mode"] = mode
    dur = s.get("duration_s")
    if dur is not None and (not isinstance(dur, (int, float)) or isinstance(dur, bool) or dur <= 0):
        _fail(path, "sweep.duration_s", "expected a positive number")
    spec["duration_s"] = dur
    agents = s.get("agents")
    if agents is not None and (not isinstance(agents, int) or isinstance(agents, bool) or agents < 1):
        _fail(path, "sweep.agents", "expected a positive integer")
    spec["agents"] = agents
    fixed = s.get("set") or {}
    if not isinstance(fixed, dict):
        _fail(path, "sweep.set", "expected a mapping of key -> value")
    spec["set"] = {}
    for k, v in fixed.items():
        k = str(k)
        if k.startswith("scenario."):
            k = k[len("scenario."):]
        spec["set"][k] = _resolve_if_path(k, v, sdir)
    spec["axes"] = [(k, [_resolve_if_path(k, x, sdir) for x in vals] if k != "scenario" else vals)
                    for k, vals in spec["axes"]]
    t = s.get("timeout_s")
    if t is not None and (not isinstance(t, (int, float)) or t <= 0):
        _fail(path, "sweep.timeout_s", "expected a positive number")
    spec["timeout_s"] = t
    la = s.get("launch_args") or []
    if not isinstance(la, list) or not all(isinstance(x, (str, int, float)) for x in la):
        _fail(path, "sweep.launch_args", "expected a list of strings")
    for a in la:
        if str(a) in ("--out", "--mode", "--duration", "--agents", "--bin-dir", "--no-report"):
            _fail(path, "sweep.launch_args", "%s is set by the sweep" % a)
    spec["launch_args"] = [str(x) for x in la]
    return spec


def _scenario_path(path, sdir, v):
    if not isinstance(v, str):
        _fail(path, "sweep.scenario", "expected a file path")
    p = v if os.path.isabs(v) else os.path.normpath(os.path.join(sdir, v))
    if not os.path.isfile(p):
        _fail(path, "sweep.scenario", "no such file: %s" % p)
    return p


def _resolve_if_path(key, v, base_dir):
    if key in PATH_KEYS and isinstance(v, str) and not os.path.isabs(v):
        return os.path.normpath(os.path.join(base_dir, v))
    return v


def value_label(key, v):
    if key == "scenario":
        return os.path.splitext(os.path.basename(v))[0]
    if key in PATH_KEYS and isinstance(v, str):
        return os.path.splitext(os.path.basename(v))[0]
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, dict)):
        return json.dumps(v, separators=(",", ":"))
    return str(v)


def _safe(s):
    out = "".join(c if c.isalnum() or c in "._-=+,[]" else "_" for c in s)
    return out[:120]


def plan_runs(spec):
    """Grid points (cartesian product of the axes, in file order) and their runs
    (seeds, then repetitions, innermost): run ids and folders are stable."""
    points = [[]]
    for key, vals in spec["axes"]:
        points = [p + [(key, v)] for p in points for v in vals]
    runs, pts = [], []
    for pvals in points:
        label = "__".join("%s=%s" % (k.split(".")[-1] if k != "scenario" else "scenario", value_label(k, v))
                          for k, v in pvals) or "base"
        pid = _safe(label)
        point = {"id": pid, "values": pvals, "runs": []}
        pts.append(point)
        for seed in spec["seeds"]:
            for rep in range(1, spec["repetitions"] + 1):
                rid = "seed-%s" % (seed if seed is not None else "scenario")
                if spec["repetitions"] > 1:
                    rid += "-rep-%d" % rep
                run = {"id": pid + "/" + rid, "point": pid, "values": pvals, "seed": seed, "rep": rep}
                point["runs"].append(run)
                runs.append(run)
    ids = [p["id"] for p in pts]
    if len(set(ids)) != len(ids):
        raise SpecError("%s: sweep.axes: two grid points get the same folder name; make the values differ "
                        "in their labels" % spec["file"])
    return pts, runs


# ---------------------------------------------------------------------------
# Derived scenario of one run.

def _get(d, dotted):
    for part in dotted.split("."):
        if not isinstance(d, dict) or part not in d:
            return None
        d = d[part]
    return d


def _set(d, dotted, value):
    parts = dotted.split(".")
    for part in parts[:-1]:
        if part not in d or d[part] is None:
            d[part] = {}
        if not isinstance(d[part], dict):
            raise SpecError("cannot set %s: %s is not a mapping" % (dotted, part))
        d = d[part]
    d[parts[-1]] = value


def derived_scenario(spec, run, cache):
    """(text of the run's scenario file, scenario path, launcher arguments)."""
    values = dict(run["values"])
    base = values.pop("scenario", None) or spec["scenario"]
    if base not in cache:
        with open(base) as f:
            doc = yaml.safe_load(f)
        if not isinstance(doc, dict) or not isinstance(doc.get("scenario"), dict):
            raise SpecError("%s: expected a top-level 'scenario' mapping" % base)
        bdir = os.path.dirname(base)
        for k in PATH_KEYS:
            v = _get(doc["scenario"], k)
            if isinstance(v, str) and v and not os.path.isabs(v):
                _set(doc["scenario"], k, os.path.normpath(os.path.join(bdir, v)))
        cache[base] = doc
    doc = copy.deepcopy(cache[base])
    sc = doc["scenario"]
    agents = spec["agents"]
    for k, v in list(spec["set"].items()) + list(values.items()):
        if k == "agents":
            agents = v
            continue
        _set(sc, k, copy.deepcopy(v))
    if run["seed"] is not None:
        sc["seed"] = run["seed"]
    sc["mode"] = spec["mode"]
    if spec["duration_s"] is not None:
        sc["duration_s"] = spec["duration_s"]
    header = ("# Derived by tools/swarm-sweep from %s (sweep %s, run %s).\n"
              "# Paths are absolute; only the keys the sweep sets differ from the base.\n"
              % (base, spec["file"], run["id"]))
    text = header + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=120)
    args = ["--agents", str(agents)] if agents is not None else []
    return text, base, args + spec["launch_args"]


def inputs_digest(text, args, doc_paths):
    h = hashlib.sha256()
    h.update(text.encode())
    h.update(json.dumps(args).encode())
    for p in doc_paths:  # the files the scenario names: a changed world is a different run
        try:
            with open(p, "rb") as f:
                h.update(f.read())
        except OSError:
            h.update(b"missing:" + p.encode())
    return h.hexdigest()


def referenced_files(text):
    sc = yaml.safe_load(text)["scenario"]
    return [v for v in (_get(sc, k) for k in PATH_KEYS) if isinstance(v, str) and v]


# ---------------------------------------------------------------------------
# Running.

def write_json_atomic(path, obj):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=False)
        f.write("\n")
    os.replace(tmp, path)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def last_problem(path, limit=300):
    """The launcher output's most telling line (an error, else the last line)."""
    try:
        with open(path, errors="replace") as f:
            lines = [l.strip() for l in f if l.strip()]
    except OSError:
        return ""
    for l in reversed(lines):
        low = l.lower()
        if "error" in low or "invalid" in low or "failed" in low or "died" in low:
            return l[:limit]
    return lines[-1][:limit] if lines else ""


def _die_with_parent():
    """In the child before exec: SIGKILL when the sweep's thread that started it
    dies (even by SIGKILL), so no run flies on unowned; netns_run.sh's unshare
    --kill-child then takes the whole namespace with it."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


class Runner:
    def __init__(self, args, spec):
        self.args = args
        self.spec = spec
        self.bin = args.bin_dir
        self.stop = threading.Event()
        self.lock = threading.Lock()
        self.procs = set()

    def _call(self, cmd, log_path, timeout_s):
        """Runs cmd in its own process group; returns (exit code, timed out)."""
        if self.stop.is_set():
            return None, False
        # tests/netns_run.sh skips the unshare when it believes it already runs
        # in its own namespace: every run must get a fresh one, even when the
        # sweep itself runs inside netns_run.sh.
        env = dict(os.environ)
        env.pop("SWARM_IN_NETNS", None)
        with open(log_path, "wb") as log:
            p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                 start_new_session=True, env=env, preexec_fn=_die_with_parent)
        with self.lock:
            self.procs.add(p)
        timed_out = False
        try:
            try:
                rc = p.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                timed_out = True
                self._terminate(p)
                rc = p.wait()
        finally:
            with self.lock:
                self.procs.discard(p)
        return rc, timed_out

    @staticmethod
    def _terminate(p):
        try:
            os.killpg(p.pid, signal.SIGTERM)
        except ProcessLookupError:
            return
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def interrupt(self):
        self.stop.set()
        with self.lock:
            procs = list(self.procs)
        for p in procs:
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass

    def kill_remaining(self):
        with self.lock:
            procs = list(self.procs)
        for p in procs:
            self._terminate(p)

    def run(self, run):
        """Flies (or finishes) one run; returns its record, or None when interrupted."""
        d = run["dir"]
        os.makedirs(d, exist_ok=True)
        scen = os.path.join(d, "scenario.yaml")
        t0 = time.monotonic()
        ex = read_json(os.path.join(d, LAUNCH_EXIT))
        flown_before = ex is not None and ex.get("inputs") == run["inputs"] and ex.get("exit_code") == 0 and \
            os.path.isfile(os.path.join(d, "swarm.lcmlog"))
        if not flown_before:
            for f in (LAUNCH_EXIT, RECORD, "metrics.json"):
                if os.path.exists(os.path.join(d, f)):
                    os.remove(os.path.join(d, f))
            with open(scen, "w") as f:
                f.write(run["text"])
            cmd = ([getattr(self.args, "netns_run", NETNS_RUN)] if self.args.netns else []) + [
                os.path.join(self.bin, "swarm-launch"), scen, "--out", d, "--quiet", "--no-report",
                "--bin-dir", self.bin] + run["launch_args"]
            rc, timed_out = self._call(cmd, os.path.join(d, "launch.txt"), run["timeout_s"])
            if rc is None or (self.stop.is_set() and not timed_out):
                return None  # interrupted: no record, flown again next time
            write_json_atomic(os.path.join(d, LAUNCH_EXIT), {"inputs": run["inputs"], "exit_code": rc,
                                                             "timed_out": timed_out,
                                                             "wall_s": round(time.monotonic() - t0, 3)})
            if timed_out:
                return self._record(run, "failed", "timed out after %.0f s (swarm-launch killed)" % run["timeout_s"],
                                    t0, rc)
            if rc != 0:
                reason = LAUNCH_EXIT_REASONS.get(rc, "swarm-launch exit %d" % rc)
                detail = last_problem(os.path.join(d, "launch.txt"))
                return self._record(run, "failed", "swarm-launch exit %d (%s)%s" % (
                    rc, reason, ": " + detail if detail else ""), t0, rc)
        metrics = load_metrics_json(os.path.join(d, "metrics.json"))
        if metrics is None:
            cmd = [os.path.join(self.bin, "swarm-report"), os.path.join(d, "swarm.lcmlog"), "--out", d, "-q"]
            if not self.args.run_plots:
                cmd.append("--no-plots")
            os.makedirs(os.path.join(d, "logs"), exist_ok=True)
            rc, timed_out = self._call(cmd, os.path.join(d, "logs", "sweep_report.log"), 600)
            if rc is None or (self.stop.is_set() and not timed_out):
                return None
            metrics = load_metrics_json(os.path.join(d, "metrics.json"))
            if rc != 0 or metrics is None:
                return self._record(run, "failed", "swarm-report exit %s%s" % (
                    rc, " (timed out)" if timed_out else "") + (": no complete metrics.json" if metrics is None
                                                                  else ""), t0, 0)
        try:
            digest = log_digest(os.path.join(d, "swarm.lcmlog"))
        except (OSError, ValueError) as e:
            digest = {"log": None, "error": str(e)}
        rec = self._record(run, "ok", "", t0, 0, metrics=run_metrics(metrics, d), digest=digest)
        if self.args.drop_logs:
            os.remove(os.path.join(d, "swarm.lcmlog"))
        return rec

    def run_retrying_late(self, run, retries):
        """run(), flown again up to `retries` times while its log has late
        messages (the flight is the same in lockstep, its measurement not
        complete) or its lockstep barrier timed out (the flight itself
        depended on the load)."""
        rec = self.run(run)
        for attempt in range(1, retries + 1):
            m = (rec or {}).get("metrics") or {}
            if not rec or rec["status"] != "ok" or not (m.get("late_messages") or m.get("barrier_timeouts")):
                break
            os.remove(os.path.join(run["dir"], LAUNCH_EXIT))
            again = self.run(run)
            if again is None:
                return None
            again["late_retries"] = attempt
            write_json_atomic(os.path.join(run["dir"], RECORD), again)
            rec = again
        return rec

    def _record(self, run, status, reason, t0, rc, metrics=None, digest=None):
        ex = read_json(os.path.join(run["dir"], LAUNCH_EXIT)) or {}
        rec = {"schema": RECORD_SCHEMA, "run": run["id"], "point": run["point"],
               "values": [[k, v] for k, v in run["values"]], "seed": run["seed"], "rep": run["rep"],
               "status": status, "reason": reason, "launch_exit_code": rc, "inputs": run["inputs"],
               "flight_wall_s": ex.get("wall_s"), "wall_s": round(time.monotonic() - t0, 3),
               "finished_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
               "metrics": metrics, "digest": digest}
        write_json_atomic(os.path.join(run["dir"], RECORD), rec)
        return rec


# ---------------------------------------------------------------------------
# On a Dask cluster: each run is one task; the worker flies it in a scratch
# folder of its own (its own network namespace, its build) and returns the
# run's small files; the client writes them into DIR/runs/<run> and tables
# them exactly as a local pool's runs.

# Files a worker sends back (the log only with --fetch-logs).
REMOTE_FILES = ("sweep_run.json", "metrics.json", "scenario.yaml", "launch.txt", "launch_exit.json",
                "launch_events.jsonl", "formation.yaml", "positions.csv", "targets.csv", "tracking_error.csv",
                "accelerations.csv", "ranges.csv", "safety.csv", "events.csv", "formation_snapshots.csv",
                "obstacles.csv")


def remote_run(task):
    """Runs on a Dask worker: flies task["run"] and returns its record and files."""
    import socket
    import tempfile
    from types import SimpleNamespace
    scratch = tempfile.mkdtemp(prefix="swarm-sweep-")
    try:
        args = SimpleNamespace(bin_dir=task["bin_dir"], netns=task["netns"], netns_run=task["netns_run"],
                               run_plots=False, drop_logs=False)
        run = dict(task["run"], dir=os.path.join(scratch, "run"))
        rec = Runner(args, None).run_retrying_late(run, task.get("retry_late", 0))
        names = list(REMOTE_FILES) + (["swarm.lcmlog"] if task["fetch_logs"] else [])
        files = {}
        for n in names:
            path = os.path.join(run["dir"], n)
            if os.path.isfile(path):
                with open(path, "rb") as f:
                    files[n] = f.read()
        return {"record": rec, "files": files, "worker": socket.gethostname()}
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def run_on_cluster(args, spec, todo, records, prog, on_interrupt):
    """Submits every run of todo to the Dask scheduler args.cluster (an address
    or a scheduler file); returns True when interrupted."""
    try:
        from distributed import Client, wait
    except ImportError:
        print("swarm-sweep: --cluster needs Dask distributed (apt-get install python3-distributed)", file=sys.stderr)
        raise SystemExit(2)
    if os.path.isfile(args.cluster):
        client = Client(scheduler_file=args.cluster, timeout=30)
    else:
        client = Client(args.cluster, timeout=30)
    try:
        # The workers import this file by name (their own copy, sent here),
        # and use the build and the checkout at the same paths as here.
        client.upload_file(os.path.abspath(__file__))
        import swarm_sweep as mod
        if not client.nthreads():
            print("swarm-sweep: waiting for a worker to join %s" % client.scheduler.address, file=sys.stderr)
            try:
                client.wait_for_workers(1, timeout=120)
            except Exception as e:
                print("swarm-sweep: no worker joined %s in 120 s (%s)" % (client.scheduler.address, e),
                      file=sys.stderr)
                raise SystemExit(2)
        prog.jobs = max(1, sum(client.nthreads().values()))
        if not args.quiet:
            print("swarm-sweep: cluster %s: %d workers, %d threads" % (
                client.scheduler.address, len(client.nthreads()), prog.jobs), file=sys.stderr)
        futures = {}
        for r in todo:
            task = {"run": {k: r[k] for k in ("id", "point", "values", "seed", "rep", "text", "launch_args",
                                              "inputs", "timeout_s")},
                    "bin_dir": args.bin_dir, "netns": args.netns, "netns_run": NETNS_RUN,
                    "fetch_logs": args.fetch_logs, "retry_late": args.retry_late}
            futures[client.submit(mod.remote_run, task, pure=False, key="swarm-sweep-" + hashlib.sha256(
                (r["inputs"] + r["id"] + str(time.time())).encode()).hexdigest()[:24])] = r
        pending = set(futures)
        while pending:
            if on_interrupt():
                client.cancel(list(pending))  # runs already flying finish on their workers, unread
                return True
            with prog.lock:
                prog.flying = min(len(pending), prog.jobs)
            try:
                done, _ = wait(list(pending), timeout=0.5, return_when="FIRST_COMPLETED")
            except Exception as e:  # the wait's timeout (its class differs between versions)
                if "timeout" in type(e).__name__.lower():
                    continue
                raise
            for fut in done:
                pending.discard(fut)
                r = futures[fut]
                try:
                    res = fut.result()
                except Exception as e:  # the worker died or raised: a failed run with its reason
                    os.makedirs(r["dir"], exist_ok=True)
                    rec = Runner(args, spec)._record(dict(r), "failed", "cluster task failed: %s" % e,
                                                     time.monotonic(), None)
                else:
                    rec = res["record"]
                    if rec is not None:
                        if os.path.isdir(r["dir"]):
                            shutil.rmtree(r["dir"])
                        os.makedirs(r["dir"])
                        for name, data in res["files"].items():
                            if name == RECORD:
                                continue
                            with open(os.path.join(r["dir"], name), "wb") as f:
                                f.write(data)
                        rec["worker"] = res["worker"]
                        write_json_atomic(os.path.join(r["dir"], RECORD), rec)  # last: the run is done
                if rec is not None:
                    records[r["id"]] = rec
                    with prog.lock:
                        prog.flying += 1  # update() counts this one as landed
                    prog.update(rec=rec)
        return False
    finally:
        client.close()


def existing_record(run, retry_failed):
    rec = read_json(os.path.join(run["dir"], RECORD))
    if not rec or rec.get("schema") != RECORD_SCHEMA or rec.get("inputs") != run["inputs"]:
        return None
    if rec.get("status") == "ok":
        metrics = load_metrics_json(os.path.join(run["dir"], "metrics.json"))
        if metrics is None:
            return None
        # Tabled from the run's metrics.json, so that a run flown before a
        # column was added has it too.
        rec["metrics"] = run_metrics(metrics, run["dir"])
        return rec
    return None if retry_failed else rec


def fmt_dur(s):
    s = int(round(s))
    if s >= 3600:
        return "%dh%02dm" % (s // 3600, (s % 3600) // 60)
    if s >= 60:
        return "%dm%02ds" % (s // 60, s % 60)
    return "%ds" % s


class Progress:
    def __init__(self, total, resumed, jobs, quiet):
        self.total, self.resumed, self.jobs, self.quiet = total, resumed, jobs, quiet
        self.done = resumed
        self.failed = 0
        self.flying = 0
        self.walls = []
        self.t0 = time.monotonic()
        self.tty = sys.stderr.isatty()
        self.lock = threading.Lock()

    def update(self, rec=None, started=False):
        with self.lock:
            if started:
                self.flying += 1
            if rec is not None:
                self.flying -= 1
                self.done += 1
                self.walls.append(rec["wall_s"])
                if rec["status"] != "ok":
                    self.failed += 1
            if self.quiet:
                return
            left = self.total - self.done
            if self.walls:
                eta = "~%s left" % fmt_dur(sum(self.walls) / len(self.walls) * left / max(1, self.jobs))
            else:
                eta = "estimating time left"
            line = "swarm-sweep: %d/%d runs done (%d resumed, %d failed), %d flying, %s elapsed, %s" % (
                self.done, self.total, self.resumed, self.failed, self.flying,
                fmt_dur(time.monotonic() - self.t0), eta if left else "finished")
            if self.tty:
                sys.stderr.write("\r\033[K" + line)
            elif rec is not None or started is False:
                sys.stderr.write(line + "\n")
            sys.stderr.flush()

    def close(self):
        if self.tty and not self.quiet:
            sys.stderr.write("\n")


# ---------------------------------------------------------------------------
# Tables and plots.

def fmt_num(v, digits):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    return "%.*f" % (digits, v)


def csv_num(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    return repr(v) if isinstance(v, float) else str(v)


def run_cell(m, key, digits):
    v = m.get(key)
    if key == "formed_at_s" and m.get("never_formed"):
        return "never"
    if key == "recovery_s" and m.get("never_recovered"):
        return "never"
    if key in ("peak_error_avoiding_m", "recovery_s") and m.get("avoidance_episodes") == 0:
        return "none" if key == "peak_error_avoiding_m" else "-"
    return fmt_num(v, digits) if v is not None else "-"


def summarise(points, records):
    out = []
    for p in points:
        recs = [records.get(r["id"]) for r in p["runs"]]
        ok = [r for r in recs if r and r["status"] == "ok"]
        failed = [r for r in recs if r and r["status"] != "ok"]
        row = {"point": p["id"], "values": p["values"], "runs": len(p["runs"]), "ok": len(ok),
               "failed": len(failed), "not_run": len(p["runs"]) - len(ok) - len(failed), "stats": {}}
        for key, _h, _u, _d in METRICS:
            row["stats"][key] = describe([r["metrics"].get(key) for r in ok])
        for f in FLAGS:
            row[f] = sum(1 for r in ok if r["metrics"].get(f))
        out.append(row)
    return out


def axis_columns(spec):
    return [k for k, _ in spec["axes"]]


def write_tables(spec, points, runs, records, out, command):
    axes = axis_columns(spec)
    summary = summarise(points, records)
    # runs.csv: every planned run, ok, failed or not run.
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "point"] + axes + ["seed", "rep", "status", "reason"] + [k for k, *_ in METRICS] +
                   FLAGS + ["wall_s", "log_digest", "dir"])
        for r in runs:
            rec = records.get(r["id"])
            vals = dict(r["values"])
            m = (rec or {}).get("metrics") or {}
            w.writerow([r["id"], r["point"]] + [value_label(a, vals[a]) for a in axes] +
                       [csv_num(r["seed"]), r["rep"], rec["status"] if rec else "not run",
                        rec["reason"] if rec else ""] + [csv_num(m.get(k)) for k, *_ in METRICS] +
                       [csv_num(m.get(fl)) if m else "" for fl in FLAGS] +
                       [csv_num(rec["wall_s"]) if rec else "",
                        ((rec or {}).get("digest") or {}).get("log") or "", os.path.relpath(r["dir"], out)])
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        head = ["point"] + axes + ["runs", "ok", "failed", "not_run"] + FLAGS
        for k, *_ in METRICS:
            head += [k + "_n", k + "_mean", k + "_std", k + "_ci95_lo", k + "_ci95_hi"]
        w.writerow(head)
        for s in summary:
            vals = dict(s["values"])
            row = [s["point"]] + [value_label(a, vals[a]) for a in axes] + [s["runs"], s["ok"], s["failed"],
                                                                           s["not_run"]] + [s[fl] for fl in FLAGS]
            for k, *_ in METRICS:
                st = s["stats"][k]
                row += [st["n"]] + [csv_num(st[x]) for x in ("mean", "std", "ci95_lo", "ci95_hi")]
            w.writerow(row)
    # results.md
    n_ok = sum(1 for r in runs if records.get(r["id"], {}).get("status") == "ok")
    n_failed = sum(1 for r in runs if r["id"] in records and records[r["id"]]["status"] != "ok")
    seeds = spec["seeds"]
    L = ["# Sweep %s" % spec["name"], ""]
    if spec["description"]:
        L += [spec["description"], ""]
    L += ["- sweep file: `%s`" % os.path.relpath(spec["file"], REPO),
          "- base scenario: %s" % ("axis `scenario`" if "scenario" not in spec else
                                   "`%s`" % os.path.relpath(spec["scenario"], REPO)),
          "- seeds: %s; repetitions: %d; mode: %s%s" % (
              "the scenario's" if seeds == [None] else _seed_text(seeds), spec["repetitions"], spec["mode"],
              "; duration %g s" % spec["duration_s"] if spec["duration_s"] else ""),
          "- runs: %d planned, %d ok, %d failed, %d not run" % (len(runs), n_ok, n_failed,
                                                               len(runs) - n_ok - n_failed),
          "- written %s by `%s`" % (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), command), "",
          "## Per point of the grid", "",
          "mean ± standard deviation [95%% interval, Student t] over each point's seeds%s; a metric that "
          "is undefined in a run (never formed, no avoidance) is left out of its statistics and counted "
          "(n = runs with a value)." % (" and repetitions" if spec["repetitions"] > 1 else ""), ""]
    heads = ["point"] + ["`%s`" % a for a in axes] + ["runs ok / failed"] + [
        "%s%s" % (h, " [%s]" % u if u else "") for _k, h, u, _d in METRICS if _k not in QUALITY]
    L += ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for s in summary:
        vals = dict(s["values"])
        cells = [s["point"]] + [value_label(a, vals[a]) for a in axes] + [
            "%d / %d%s" % (s["ok"], s["failed"], " (%d not run)" % s["not_run"] if s["not_run"] else "")]
        for k, _h, _u, dg in METRICS:
            if k in QUALITY:
                continue
            st = s["stats"][k]
            c = _stat_cell(st, dg)
            extra = []
            if k == "formed_at_s" and s["never_formed"]:
                extra.append("never: %d" % s["never_formed"])
            if k == "recovery_s" and s["never_recovered"]:
                extra.append("never: %d" % s["never_recovered"])
            if st["n"] and st["n"] != s["ok"]:
                extra.append("n=%d" % st["n"])
            cells.append(c + (" (%s)" % ", ".join(extra) if extra else ""))
        L.append("| " + " | ".join(cells) + " |")
    late = [r["id"] for r in runs if ((records.get(r["id"]) or {}).get("metrics") or {}).get("late_messages")]
    if late:
        L += ["", "%d run(s) had messages recorded late in their log (the logger fell behind on a busy machine): "
              "swarm-report leaves the ticks it could not complete out of the formation error, so those runs' "
              "error metrics rest on fewer samples (columns \"late in log\", \"error samples\" below): %s."
              % (len(late), ", ".join(late))]
    timed_out = [r["id"] for r in runs
                 if ((records.get(r["id"]) or {}).get("metrics") or {}).get("barrier_timeouts")]
    if timed_out:
        L += ["", "%d run(s) had lockstep barrier timeouts (a process starved for longer than "
              "timing.lockstep_timeout_s of wall time, so a tick went on without its answer): their flights "
              "depended on the machine's load and are not the deterministic ones (column \"barrier timeouts\" "
              "below; `--retry-late K` flies them again): %s." % (len(timed_out), ", ".join(timed_out))]
    L += ["", "## Failed runs", ""]
    failed = [r for r in runs if r["id"] in records and records[r["id"]]["status"] != "ok"]
    if failed:
        L += ["| run | reason | folder |", "|---|---|---|"]
        for r in failed:
            L.append("| %s | %s | `%s` |" % (r["id"], records[r["id"]]["reason"].replace("|", "\\|"),
                                              os.path.relpath(r["dir"], out)))
    else:
        L.append("none")
    pending = [r for r in runs if r["id"] not in records]
    if pending:
        L += ["", "## Not run yet (interrupted: run the same command again to finish)", "",
              ", ".join(r["id"] for r in pending)]
    L += ["", "## Every run", ""]
    heads = ["run", "status"] + [h for _k, h, _u, _d in METRICS] + ["wall [s]", "log digest"]
    L += ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for r in runs:
        rec = records.get(r["id"])
        if not rec:
            L.append("| %s | not run |%s" % (r["id"], " |" * (len(heads) - 2)))
            continue
        m = rec.get("metrics") or {}
        cells = [r["id"], rec["status"]] + [run_cell(m, k, dg) if m else "" for k, _h, _u, dg in METRICS] + [
            "%.1f" % rec["wall_s"], (((rec.get("digest") or {}).get("log")) or "")[:12]]
        L.append("| " + " | ".join(cells) + " |")
    with open(os.path.join(out, "results.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    return summary


def _seed_text(seeds):
    if len(seeds) > 2 and seeds == list(range(seeds[0], seeds[-1] + 1)):
        return "%d-%d (%d)" % (seeds[0], seeds[-1], len(seeds))
    return ", ".join(str(s) for s in seeds)


def _stat_cell(st, digits):
    if st["n"] == 0:
        return "-"
    if st["std"] is None:
        return fmt_num(st["mean"], digits)
    return "%s ± %s [%s, %s]" % (fmt_num(st["mean"], digits), fmt_num(st["std"], digits),
                                 fmt_num(st["ci95_lo"], digits), fmt_num(st["ci95_hi"], digits))


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def write_plots(spec, points, runs, records, out):
    """One PNG per (metric, axis): every run as a point, and for numeric axes the
    mean with its 95% interval per value; one series per combination of the other
    axes. Seeds are an axis too when there are several."""
    gp = shutil.which("gnuplot")
    if not gp:
        return "gnuplot not found (apt-get install gnuplot-nox): no plots"
    pdir = os.path.join(out, "plots")
    ddir = os.path.join(pdir, "data")
    os.makedirs(ddir, exist_ok=True)
    plot_axes = list(spec["axes"])
    if len(spec["seeds"]) > 1:
        plot_axes.append(("seed", spec["seeds"]))
    ok = [(r, records[r["id"]]) for r in runs if records.get(r["id"], {}).get("status") == "ok"]
    if not ok or not plot_axes:
        return "nothing to plot"
    script = []
    made = 0
    for axis, vals in plot_axes:
        numeric = all(_is_number(v) for v in vals)
        xs = {json.dumps(v, sort_keys=True): (v if numeric else i) for i, v in enumerate(vals)}
        others = [a for a, _ in spec["axes"] if a != axis]
        for key, head, unit, _d in METRICS:
            series = {}
            for r, rec in ok:
                m = rec["metrics"].get(key)
                if m is None:
                    continue
                vd = dict(r["values"])
                xv = r["seed"] if axis == "seed" else vd[axis]
                label = ", ".join("%s=%s" % (a.split(".")[-1], value_label(a, vd[a])) for a in others) or "runs"
                series.setdefault(label, []).append((xs[json.dumps(xv, sort_keys=True)], m))
            if not series:
                continue
            name = "%s_vs_%s" % (key, _safe(axis.split(".")[-1] if axis != "scenario" else "scenario"))
            runs_dat = os.path.join(ddir, name + ".runs.dat")
            mean_dat = os.path.join(ddir, name + ".means.dat")
            labels = sorted(series)
            with open(runs_dat, "w") as f, open(mean_dat, "w") as g:
                for lab in labels:
                    f.write("# %s\n" % lab)
                    g.write("# %s\n" % lab)
                    by_x = {}
                    for x, y in series[lab]:
                        f.write("%r %r\n" % (x, float(y)))
                        by_x.setdefault(x, []).append(y)
                    for x in sorted(by_x):
                        st = describe(by_x[x])
                        lo = st["ci95_lo"] if st["ci95_lo"] is not None else st["mean"]
                        hi = st["ci95_hi"] if st["ci95_hi"] is not None else st["mean"]
                        g.write("%r %r %r %r\n" % (x, st["mean"], lo, hi))
                    f.write("\n\n")
                    g.write("\n\n")
            script += ["set output '%s'" % os.path.join(pdir, name + ".png"),
                       "set title \"%s vs %s\" noenhanced" % (head, axis),
                       "set xlabel \"%s\" noenhanced" % axis,
                       "set ylabel \"%s%s\" noenhanced" % (head, " [%s]" % unit if unit else "")]
            if axis == "seed" and len(vals) <= 25:
                script.append("set xtics 1")
            elif numeric:
                script.append("set xtics autofreq")
                script.append("set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05")
            else:
                tics = ", ".join('"%s" %d' % (value_label(axis, v), i) for i, v in enumerate(vals))
                script.append("set xtics (%s) rotate by -20" % tics)
                script.append("set offsets 0.5, 0.5, graph 0.05, graph 0.05")
            parts = []
            for i, lab in enumerate(labels):
                parts.append("'%s' index %d using 1:2 with points pt 7 ps 0.6 lc %d title \"%s\" noenhanced" % (
                    runs_dat, i, i + 1, lab))
                if axis == "seed":  # the seeds are samples: their mean and 95% interval as lines
                    st = describe([y for _x, y in series[lab]])
                    parts.append("%r with lines lw 1.5 lc %d title \"%s: mean\" noenhanced" % (st["mean"], i + 1, lab))
                    if st["ci95_lo"] is not None:
                        parts.append("%r with lines dt 2 lc %d title \"95%% interval\"" % (st["ci95_lo"], i + 1))
                        parts.append("%r with lines dt 2 lc %d notitle" % (st["ci95_hi"], i + 1))
                else:
                    # a line between values only where the axis is numeric
                    parts.append("'%s' index %d using 1:2:3:4 with %s lw 1.5 lc %d title \"%s: mean, 95%% "
                                 "interval\" noenhanced" % (mean_dat, i, "yerrorlines" if numeric else "yerrorbars",
                                                            i + 1, lab))
            script.append("plot " + ", ".join(parts))
            made += 1
    head = ["set terminal pngcairo size 900,520 noenhanced font ',10'", "set grid", "set key outside right top",
            "set key noenhanced"]
    gp_path = os.path.join(pdir, "plots.gp")
    with open(gp_path, "w") as f:
        f.write("\n".join(head + script) + "\n")
    r = subprocess.run([gp, gp_path], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        return "gnuplot failed: %s" % r.stdout.decode(errors="replace").strip()[-300:]
    return "%d plots in %s" % (made, os.path.relpath(pdir, out))


# ---------------------------------------------------------------------------

def parse_seeds(text):
    try:
        if "-" in text.strip("-"):
            a, b = text.split("-", 1)
            seeds = list(range(int(a), int(b) + 1))
        else:
            seeds = [int(x) for x in text.split(",") if x.strip()]
    except ValueError:
        seeds = []
    if not seeds or len(set(seeds)) != len(seeds):
        raise SpecError("--seeds: expected A-B or A,B,C (distinct integers), got %r" % text)
    return seeds


def default_bin_dir():
    if os.environ.get("SWARM_BIN_DIR"):
        return os.environ["SWARM_BIN_DIR"]
    return os.path.join(REPO, os.environ.get("BUILD_DIR", "build"), "bin")


def parse_args(argv):
    ap = argparse.ArgumentParser(
        prog="swarm-sweep", description="Runs a sweep of lockstep swarm-launch runs and tables their metrics.",
        epilog="Each run: DIR/runs/<point>/seed-<s>[-rep-<r>]/ (scenario.yaml, swarm.lcmlog, metrics.json, "
               "sweep_run.json). Tables: DIR/runs.csv, DIR/summary.csv, DIR/results.md; plots: DIR/plots/. "
               "Run the same command again to resume.")
    ap.add_argument("spec", help="sweep file (YAML; tools/sweep/README.md)")
    ap.add_argument("--out", required=True, help="sweep folder (created; reused to resume)")
    ap.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1,
                    help="runs at once (default: the number of cores, %(default)s)")
    ap.add_argument("--bin-dir", default=default_bin_dir(),
                    help="build's bin folder (default $SWARM_BIN_DIR, else $BUILD_DIR/bin: %(default)s)")
    ap.add_argument("--duration", type=float, help="override every run's duration_s [s of simulated time]")
    ap.add_argument("--seeds", help="override the sweep file's seeds: A-B or A,B,C")
    ap.add_argument("--no-plots", action="store_true", help="no gnuplot figures of the sweep")
    ap.add_argument("--run-plots", action="store_true", help="let swarm-report draw each run's own plots (slower)")
    ap.add_argument("--drop-logs", action="store_true",
                    help="delete each run's swarm.lcmlog once measured and digested (saves ~1 MB per simulated s)")
    ap.add_argument("--retry-failed", action="store_true", help="fly failed runs again (ok runs are kept)")
    ap.add_argument("--retry-late", type=int, default=0, metavar="K",
                    help="fly a run again, up to K times, while its log has messages recorded late (a busy "
                         "machine: its error metrics then rest on fewer samples) or its lockstep barrier timed "
                         "out (its flight depended on the load); default 0: flag them only")
    ap.add_argument("--table-only", action="store_true", help="fly nothing: table the runs already done")
    ap.add_argument("--dry-run", action="store_true", help="print the planned runs and exit")
    ap.add_argument("--no-netns", action="store_true",
                    help="do not give each run its own network namespace (runs then hear each other: -j 1 only)")
    ap.add_argument("--cluster", metavar="ADDRESS|FILE",
                    help="fly the runs on a Dask cluster: the scheduler's address (tcp://host:8786) or its "
                         "scheduler file; every worker needs this checkout and its build at the same paths, "
                         "and root for the namespaces")
    ap.add_argument("--fetch-logs", action="store_true", help="with --cluster: bring each run's swarm.lcmlog back too")
    ap.add_argument("-q", "--quiet", action="store_true", help="no progress line")
    a = ap.parse_args(argv)
    if a.jobs < 1:
        ap.error("-j must be >= 1")
    a.bin_dir = os.path.abspath(a.bin_dir)  # the launcher and cluster workers get it as is
    return a


def main(argv):
    args = parse_args(argv)
    try:
        spec = load_spec(args.spec)
        if args.duration is not None:
            if args.duration <= 0:
                raise SpecError("--duration must be positive")
            spec["duration_s"] = args.duration
        if args.seeds is not None:
            spec["seeds"] = parse_seeds(args.seeds)
        points, runs = plan_runs(spec)
        out = os.path.abspath(args.out)
        cache = {}
        for r in runs:
            r["dir"] = os.path.join(out, "runs", r["id"])
            r["text"], r["base"], r["launch_args"] = derived_scenario(spec, r, cache)
            r["inputs"] = inputs_digest(r["text"], r["launch_args"], referenced_files(r["text"]))
            dur = yaml.safe_load(r["text"])["scenario"].get("duration_s") or 60
            r["timeout_s"] = spec["timeout_s"] or 300 + 20 * float(dur)
    except SpecError as e:
        print("swarm-sweep: %s" % e, file=sys.stderr)
        return 2
    if args.dry_run:
        for r in runs:
            print("%s  %s  %s" % (r["id"], os.path.relpath(r["base"], REPO), " ".join(r["launch_args"])))
        print("%d runs in %d points" % (len(runs), len(points)))
        return 0
    args.netns = not args.no_netns
    if not args.table_only:
        if not os.access(os.path.join(args.bin_dir, "swarm-launch"), os.X_OK):
            print("swarm-sweep: no swarm-launch in %s (build first, or pass --bin-dir / set SWARM_BIN_DIR)"
                  % args.bin_dir, file=sys.stderr)
            return 2
        if args.netns and os.geteuid() != 0 and not args.cluster:  # on a cluster the workers need root
            print("swarm-sweep: not root, so no network namespace per run: runs go one at a time (-j 1) on "
                  "this host's multicast route (ip route add 224.0.0.0/4 dev lo)", file=sys.stderr)
            args.netns = False
        if not args.netns and args.jobs > 1:
            print("swarm-sweep: without namespaces concurrent runs would hear each other: -j 1", file=sys.stderr)
            args.jobs = 1
    os.makedirs(out, exist_ok=True)
    lock = open(os.path.join(out, ".swarm-sweep.lock"), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        print("swarm-sweep: another swarm-sweep is using %s" % out, file=sys.stderr)
        return 2
    command = "tools/swarm-sweep " + " ".join(argv)
    plan = {"sweep": spec["file"], "name": spec["name"], "out": out, "command": command,
            "runs": [{"id": r["id"], "dir": os.path.relpath(r["dir"], out), "inputs": r["inputs"]} for r in runs]}
    write_json_atomic(os.path.join(out, "plan.json"), plan)
    shutil.copyfile(spec["file"], os.path.join(out, "sweep.yaml"))

    records, todo = {}, []
    for r in runs:
        rec = existing_record(r, args.retry_failed)
        if rec is not None:
            records[r["id"]] = rec
        elif not args.table_only:
            todo.append(r)
    resumed = len(records)
    interrupted = False
    t_start = time.monotonic()
    if todo:
        runner = Runner(args, spec)
        prog = Progress(len(runs) if not args.table_only else resumed, resumed, args.jobs, args.quiet)

        def on_signal(signum, _frame):
            nonlocal interrupted
            interrupted = True
            runner.interrupt()

        old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        queue = list(todo)
        qlock = threading.Lock()

        def worker():
            while not runner.stop.is_set():
                with qlock:
                    if not queue:
                        return
                    r = queue.pop(0)
                prog.update(started=True)
                try:
                    rec = runner.run_retrying_late(r, args.retry_late)
                except Exception as e:  # a bug or an I/O error: record it, never drop the run
                    rec = runner._record(r, "failed", "swarm-sweep error: %s" % e, time.monotonic(), None)
                if rec is None:
                    with prog.lock:
                        prog.flying -= 1
                    continue
                records[r["id"]] = rec
                prog.update(rec=rec)

        threads = [threading.Thread(target=worker, daemon=True) for _ in range(min(args.jobs, len(todo)))]
        if args.cluster:
            threads = []
            if not args.quiet:
                print("swarm-sweep: %s: %d runs, %d already done, %d to fly on the cluster, out %s" % (
                    spec["name"], len(runs), resumed, len(todo), out), file=sys.stderr)
            interrupted = run_on_cluster(args, spec, todo, records, prog, lambda: interrupted) or interrupted
        elif not args.quiet:
            print("swarm-sweep: %s: %d runs (%d points x %d seeds x %d repetitions), %d already done, %d to fly, "
                  "-j %d, out %s" % (spec["name"], len(runs), len(points), len(spec["seeds"]), spec["repetitions"],
                                     resumed, len(todo), args.jobs, out), file=sys.stderr)
        for t in threads:
            t.start()
        for t in threads:
            while t.is_alive():
                t.join(0.5)
        runner.kill_remaining()
        prog.close()
        for s, h in old.items():
            signal.signal(s, h)
    # The table's metrics are read from each run's metrics.json now (the record
    # keeps the ones of its day): a changed definition needs no new flight.
    for r in runs:
        rec = records.get(r["id"])
        if rec and rec["status"] == "ok":
            m = load_metrics_json(os.path.join(r["dir"], "metrics.json"))
            if m is not None:
                rec["metrics"] = run_metrics(m, r["dir"])
    summary = write_tables(spec, points, runs, records, out, command)
    plots = "plots skipped (--no-plots)" if args.no_plots else write_plots(spec, points, runs, records, out)
    n_ok = sum(1 for r in records.values() if r["status"] == "ok")
    n_failed = len(records) - n_ok
    flown = len(records) - resumed
    print("swarm-sweep: %s: %d of %d runs ok, %d failed, %d not run (%d flown now, %d kept from before) in %s; "
          "tables %s/{runs.csv,summary.csv,results.md}; %s" % (
              spec["name"], n_ok, len(runs), n_failed, len(runs) - len(records), flown, resumed,
              fmt_dur(time.monotonic() - t_start), out, plots), file=sys.stderr)
    if interrupted:
        print("swarm-sweep: interrupted; run the same command again to finish the sweep", file=sys.stderr)
        return 130
    del summary
    return 0 if n_failed == 0 and len(records) == len(runs) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
