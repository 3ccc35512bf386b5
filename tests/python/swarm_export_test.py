"""swarm-export on a short lockstep flight of the paper's formation: the
MCAP file opens with the mcap reader, carries every agent's pose for every
tick of the run (the positions the agents published), Foxglove's schema
names, and the formation error swarm-report measured; swarm.log_frames gives
every logged message of every channel. Bad input: exit 2
with a message, and no file."""
import json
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
check(len(audit) == 29 and not uneven, f"read_log: rows per channel equal the audit's logged counts on {len(audit)} "
      f"channels (differing: {uneven})")

poses, schemas, errors = {}, {}, []
with open(out, "rb") as f:
    for schema, channel, message in make_reader(f).iter_messages():
        schemas[channel.topic] = (schema.name, schema.encoding, channel.message_encoding)
        body = json.loads(message.data)
        if channel.topic.endswith("/pose"):
            poses.setdefault(channel.topic, {})[message.log_time] = body["pose"]["position"]
        elif channel.topic == "/formation_error":
            errors.append(body["error_m"])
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
m = load_json(os.path.join(a.out, "metrics.json"))
check(len(errors) == m["formation_error_samples"] and errors and
      abs(errors[-1] - m["formation_error_final_m"]) < 1e-9 and abs(max(errors) - m["formation_error_max_m"]) < 1e-9,
      f"/formation_error: {len(errors)} samples, final {errors[-1] if errors else None} m, as swarm-report "
      f"({m['formation_error_samples']}, {m['formation_error_final_m']} m)")

bad = os.path.join(a.out, "not_a_log.lcmlog")
with open(bad, "w") as f:
    f.write("this is not an LCM log\n")
r = subprocess.run([f"{a.bin}/swarm-export", bad, "--mcap", out + ".bad"], capture_output=True, text=True)
check(r.returncode == 2 and "swarm-export:" in r.stderr and not os.path.exists(out + ".bad"),
      f"not a log: exit {r.returncode}, '{r.stderr.strip()}'")
finish()
