#!/usr/bin/python3
"""Unit test of tools/sweep/swarm_sweep.py's pure parts (no runs):
Student t quantiles against printed tables, the statistics of a known sample,
the sweep file's strict loading, the derived scenario (keys set by dotted
path, file paths absolute), the grid's run ids, the log digest on a log
written here, and the table's metrics from a metrics.json written here."""

import json
import os
import struct
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools", "sweep"))
import swarm_sweep as sw  # noqa: E402
import yaml  # noqa: E402

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL: " + what)


def spec_error(text, tmp, needle):
    p = os.path.join(tmp, "bad.yaml")
    with open(p, "w") as f:
        f.write(text)
    try:
        sw.load_spec(p)
    except sw.SpecError as e:
        check(needle in str(e) and p in str(e), "error names file and %r: %s" % (needle, e))
        return
    check(False, "no error for %r" % needle)


def log_event(channel, payload, n):
    c = channel.encode()
    return struct.pack(">IqqII", 0xEDA1DA01, n, 1000 * n, len(c), len(payload)) + c + payload


def main():
    # Student t, 97.5% quantiles (any statistics table).
    for df, t in ((1, 12.7062), (2, 4.3027), (4, 2.7764), (9, 2.2622), (19, 2.0930), (39, 2.0227)):
        check(abs(sw.t_quantile(0.975, df) - t) < 5e-4, "t(0.975, %d) = %.4f" % (df, sw.t_quantile(0.975, df)))
    d = sw.describe([2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0, None])
    check(d["n"] == 8 and abs(d["mean"] - 5.0) < 1e-12, "mean of the sample, None left out")
    check(abs(d["std"] - 2.138089935) < 1e-8, "sample std (n - 1)")
    half = 2.364624252 * 2.138089935 / 8 ** 0.5
    check(abs(d["ci95_lo"] - (5 - half)) < 1e-6 and abs(d["ci95_hi"] - (5 + half)) < 1e-6, "95% t interval")
    one = sw.describe([3.0])
    check(one["mean"] == 3.0 and one["std"] is None and one["ci95_lo"] is None, "one value: no spread")

    with tempfile.TemporaryDirectory() as tmp:
        scen = os.path.join(REPO, "config", "scenarios", "paper_one_side.yaml")
        spec_error("sweep: {scenario: %s, sedes: 3}\n" % scen, tmp, "sweep.sedes")
        spec_error("sweep: {seeds: 3}\n", tmp, "sweep.scenario")
        spec_error("sweep: {scenario: nowhere.yaml}\n", tmp, "no such file")
        spec_error("sweep: {scenario: %s, seeds: [1, 1]}\n" % scen, tmp, "repeated seed")
        spec_error("sweep: {scenario: %s, axes: {k: {from: 0, to: 1}}}\n" % scen, tmp, "sweep.axes.k")
        spec_error("sweep: {scenario: %s, launch_args: [--out, x]}\n" % scen, tmp, "sweep.launch_args")

        sdir = os.path.join(tmp, "sweeps")
        os.makedirs(sdir)
        p = os.path.join(sdir, "s.yaml")
        with open(p, "w") as f:
            f.write("sweep:\n"
                    "  scenario: %s\n"
                    "  seeds: {from: 3, to: 4}\n"
                    "  repetitions: 2\n"
                    "  duration_s: 12\n"
                    "  set: {scenario.sensor.noise_std_m: 0.05, world: ../w.yaml}\n"
                    "  axes:\n"
                    "    control.avoidance.k_reconfiguration: {from: 0.0, to: 0.5, step: 0.25}\n"
                    "    start.from_nominal.jitter_m: [0.3, 0.9]\n" % os.path.relpath(scen, sdir))
        spec = sw.load_spec(p)
        points, runs = sw.plan_runs(spec)
        check(len(points) == 6 and len(runs) == 24, "3 x 2 points x 2 seeds x 2 repetitions")
        check(runs[0]["id"] == "k_reconfiguration=0.0__jitter_m=0.3/seed-3-rep-1"
              and runs[1]["id"].endswith("seed-3-rep-2") and runs[2]["id"].endswith("seed-4-rep-1"),
              "run ids: point, then seed, then repetition (%s)" % runs[0]["id"])
        check(runs[-1]["point"] == "k_reconfiguration=0.5__jitter_m=0.9", "last point")
        text, base, args = sw.derived_scenario(spec, runs[-1], {})
        doc = yaml.safe_load(text)["scenario"]
        orig = yaml.safe_load(open(scen))["scenario"]
        check(base == scen and args == [], "base scenario, no extra launcher arguments")
        check(doc["seed"] == 4 and doc["duration_s"] == 12 and doc["mode"] == "lockstep", "seed, duration, mode")
        check(doc["control"]["avoidance"]["k_reconfiguration"] == 0.5, "dotted key set")
        check(doc["start"]["from_nominal"]["jitter_m"] == 0.9 and
              doc["start"]["from_nominal"]["scale"] == orig["start"]["from_nominal"]["scale"], "sibling keys kept")
        check(doc["sensor"]["noise_std_m"] == 0.05, "fixed set key (scenario. prefix accepted)")
        check(doc["world"] == os.path.join(tmp, "w.yaml"), "a path set by the sweep: relative to the sweep file")
        sdir_base = os.path.dirname(scen)
        check(doc["formation"] == os.path.normpath(os.path.join(sdir_base, orig["formation"])) and
              os.path.isfile(doc["formation"]) and os.path.isfile(doc["airframe"]),
              "the base's paths: absolute, relative to the base scenario")
        for k in orig:
            if k not in ("seed", "duration_s", "mode", "formation", "world", "airframe", "control", "start",
                         "sensor"):
                check(doc[k] == orig[k], "key %s unchanged" % k)

        # Digest: the compared channels only, order within a channel matters.
        log_a = os.path.join(tmp, "a.lcmlog")
        log_b = os.path.join(tmp, "b.lcmlog")
        ev_a = [("SWARM_POSE_1", b"p1"), ("SWARM_TICK", b"t1"), ("SWARM_STATUS_1", b"s1"), ("SWARM_CMD_4", b"c"),
                ("SWARM_POSE_1", b"p2"), ("SWARM_RUN_INFO", b"r"), ("#!mpudpm", b"x")]
        ev_b = [("SWARM_CMD_4", b"c"), ("SWARM_TICK", b"t2"), ("SWARM_POSE_1", b"p1"), ("SWARM_STATUS_1", b"s9"),
                ("SWARM_POSE_1", b"p2"), ("SWARM_RUN_INFO", b"other")]
        for path, evs in ((log_a, ev_a), (log_b, ev_b)):
            with open(path, "wb") as f:
                for i, (c, pl) in enumerate(evs):
                    f.write(log_event(c, pl, i))
        da, db = sw.log_digest(log_a), sw.log_digest(log_b)
        check(da["log"] == db["log"], "status, tick, run info and LCM's channels are not compared; the "
                                      "interleaving of channels does not matter")
        check(sorted(da["channels"]) == ["SWARM_CMD_4", "SWARM_POSE_1"] and da["channels"]["SWARM_POSE_1"][0] == 2,
              "channels and counts")
        with open(log_b, "wb") as f:
            for i, (c, pl) in enumerate([("SWARM_POSE_1", b"p2"), ("SWARM_POSE_1", b"p1"), ("SWARM_CMD_4", b"c")]):
                f.write(log_event(c, pl, i))
        check(sw.log_digest(log_b)["log"] != da["log"], "order within a channel matters")

        # Metrics as the results table defines them.
        run_dir = os.path.join(tmp, "run")
        os.makedirs(run_dir)
        with open(os.path.join(run_dir, "tracking_error.csv"), "w") as f:
            f.write("t_s,formation_error_m,e_4_m\n0.0,5.0,1\n1.0,3.0,1\n2.0,1.0,1\n3.0,2.0,1\n")
        m = {"schema": "swarm-report/1", "convergence_time_s": 2.0, "min_obstacle_clearance_m": 0.5,
             "min_interdrone_distance_m": 1.1, "collisions": 0, "formation_error_final_m": 0.01,
             "messages_dropped": 0,
             "avoidance": [{"start_s": 0.5, "peak_formation_error_m": 9.0, "recovery_time_s": 0.1},
                           {"start_s": 2.5, "peak_formation_error_m": 4.0, "recovery_time_s": 1.5},
                           {"start_s": 3.5, "peak_formation_error_m": 3.0, "recovery_time_s": 0.5}]}
        r = sw.run_metrics(m, run_dir)
        check(r["formed_at_s"] == 2.0 and r["peak_error_avoiding_m"] == 4.0 and r["recovery_s"] == 1.5 and
              r["avoidance_episodes"] == 2, "avoidance once formed only: peak, worst recovery (%s)" % r)
        check(abs(r["mean_error_formed_m"] - 1.5) < 1e-12, "mean error over t >= formed")
        m["avoidance"][2]["recovery_time_s"] = None
        r = sw.run_metrics(m, run_dir)
        check(r["recovery_s"] is None and r["never_recovered"], "an episode that never recovered")
        m["convergence_time_s"] = None
        r = sw.run_metrics(m, run_dir)
        check(r["never_formed"] and r["avoidance_episodes"] == 3 and abs(r["mean_error_formed_m"] - 2.75) < 1e-12,
              "never formed: everything counts from t = 0")
        with open(os.path.join(run_dir, "metrics.json"), "w") as f:
            f.write(json.dumps(m)[:-5])
        check(sw.load_metrics_json(os.path.join(run_dir, "metrics.json")) is None, "a cut metrics.json is incomplete")

    print("sweep_unit_test: %s" % ("FAILED (%d)" % len(failures) if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
