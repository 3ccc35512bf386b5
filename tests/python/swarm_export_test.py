"""swarm-export on a short lockstep flight of the paper's formation: the
MCAP file opens with the mcap reader, carries every agent's pose for every
tick of the run (the positions the agents published), Foxglove's schema
names, and the formation error swarm-report measured; swarm.log_frames gives
every logged message of every channel. Bad input: exit 2
with a message, and no file."""
import csv
import json
import math
import os
import subprocess

from mcap.reader import make_reader

from run_support import args, check, finish, launch, load_json
from swarm.log_frames import read_log

a = args()
rc = launch(a, "paper_free_space.yaml", "--duration", "8")
check(rc == 0, f"swarm-launch exit {rc}")
log = os.path.join(a.out, "swarm.lcmlog")
out = os.path.join(a.out, "run.mcap")
r = subprocess.run([f"{a.bin}/swarm-export", log, "--mcap", out], capture_output=True, text=True)
check(r.returncode == 0, f"swarm-export exit {r.returncode} {r.stderr.strip()}")

# Ground truth from the LCM log itself (the generated types' decode).
frames = read_log(log)
ticks = frames["SWARM_TICK"]
utime_of = dict(zip(ticks[ticks["running"] == 1]["tick"], ticks[ticks["running"] == 1]["utime"]))
info = frames["SWARM_RUN_INFO"].iloc[0]
agents = list(info["agent_id"])
check(len(utime_of) == 800 and len(agents) == 7, f"the run: {len(utime_of)} ticks, {len(agents)} agents")
# read_log: a frame per channel with a row per logged message (the launcher's audit counts them).
audit = load_json(os.path.join(a.out, "log_audit.json"))["channels"]
uneven = {ch: (len(frames.get(ch, [])), c["logged"]) for ch, c in audit.items() if len(frames.get(ch, [])) != c["logged"]}
check(all(f"SWARM_POSE_{i}" in audit for i in agents) and not uneven, f"read_log: rows per channel equal the audit's logged counts on {len(audit)} "
      f"channels (differing: {uneven})")

poses, schemas, errors, error_at = {}, {}, [], {}
with open(out, "rb") as f:
    for schema, channel, message in make_reader(f).iter_messages():
        schemas[channel.topic] = (schema.name, schema.encoding, channel.message_encoding)
        body = json.loads(message.data)
        if channel.topic.endswith("/pose"):
            poses.setdefault(channel.topic, {})[message.log_time] = body["pose"]["position"]
        elif channel.topic == "/formation_error":
            errors.append(body["error_m"])
            error_at[message.log_time] = body["error_m"]
for i in agents:
    topic = f"/agent_{i}/pose"
    lcm_poses = frames[f"SWARM_POSE_{i}"].set_index("tick")
    got = poses.get(topic, {})
    missing = [k for k, u in utime_of.items() if u * 1000 not in got]
    check(not missing, f"{topic}: a pose for each of the {len(utime_of)} ticks ({len(missing)} missing)")
    wrong = [k for k, u in utime_of.items() if u * 1000 in got and
             abs(got[u * 1000]["x"] - lcm_poses.loc[k, "p_W_0"]) + abs(got[u * 1000]["y"] - lcm_poses.loc[k, "p_W_1"]) +
             abs(got[u * 1000]["z"] - lcm_poses.loc[k, "p_W_2"]) > 1e-9]
    check(not wrong, f"{topic}: positions equal SWARM_POSE_{i}'s ({len(wrong)} differ)")
check(schemas.get("/tf") == ("foxglove.FrameTransforms", "jsonschema", "json"), f"/tf: {schemas.get('/tf')}")
check(schemas.get("/scene") == ("foxglove.SceneUpdate", "jsonschema", "json"), f"/scene: {schemas.get('/scene')}")
check(schemas.get("/agent_4/pose", ("",))[0] == "foxglove.PoseInFrame", "poses are foxglove.PoseInFrame")
# The error as swarm-report measures it: its summary and, tick by tick, its
# tracking_error.csv (printed to 5 decimals). swarm-report leaves out ticks
# whose messages it read out of tick order (their number varies from run to
# run on a loaded machine): compared where it has them; the export has all.
m = load_json(os.path.join(a.out, "metrics.json"))
check(len(errors) == len(utime_of), f"/formation_error: {len(errors)} samples, one per tick")
check(bool(errors) and abs(errors[-1] - m["formation_error_final_m"]) < 1e-9 and
      abs(max(errors) - m["formation_error_max_m"]) < 1e-9,
      f"final {errors[-1] if errors else None} m and max {max(errors) if errors else None} m as swarm-report's "
      f"({m['formation_error_final_m']} m, {m['formation_error_max_m']} m)")
by_time = {round(t_ns * 1e-9, 6): e for t_ns, e in error_at.items()}
with open(os.path.join(a.out, "tracking_error.csv")) as f:
    # Rows without a value: ticks swarm-report did not evaluate.
    rows = [r for r in csv.DictReader(f) if r["formation_error_m"] and not math.isnan(float(r["formation_error_m"]))]
off = [r["t_s"] for r in rows if abs(by_time.get(round(float(r["t_s"]), 6), -1.0) - float(r["formation_error_m"])) > 1e-5]
check(len(rows) > 0.8 * len(utime_of) and not off,
      f"equal to swarm-report's tracking_error.csv at its {len(rows)} ticks ({len(off)} differ: {off[:5]})")

bad = os.path.join(a.out, "not_a_log.lcmlog")
with open(bad, "w") as f:
    f.write("this is not an LCM log\n")
r = subprocess.run([f"{a.bin}/swarm-export", bad, "--mcap", out + ".bad"], capture_output=True, text=True)
check(r.returncode == 2 and "swarm-export:" in r.stderr and not os.path.exists(out + ".bad"),
      f"not a log: exit {r.returncode}, '{r.stderr.strip()}'")
finish()
