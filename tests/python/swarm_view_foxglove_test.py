"""swarm-view --foxglove PORT: the live run on foxglove-sdk's WebSocket
server, read by a client of the Foxglove WebSocket protocol (the venv's
`websockets`, as Foxglove would): a short lockstep flight of the paper's
formation with the view attached before it starts. foxglove-sdk 0.30.3
accepts only the subprotocol foxglove.sdk.v1 (a client offering just
foxglove.websocket.v1 gets HTTP 400 "Missing expected sec-websocket-protocol
header"); its messages are those of foxglove.websocket.v1 (serverInfo,
advertise, subscribe, binary message data), which this client speaks.
  - the server negotiates the subprotocol and advertises swarm-export's
    topics with their JSON schemas (/tf, /scene, /formation_error,
    /agent_<i>/pose as foxglove.PoseInFrame, ...);
  - subscribed, the client receives messages on the pose channels whose
    positions are positions the log has for that agent, stamped with a tick
    time of the run, and /tf with every agent;
  - the view exits 0 on SIGTERM; --foxglove with --log, and a port already
    taken, exit 2 with a message."""
import json
import os
import socket
import struct
import subprocess
import time

from websockets.sync.client import connect

from run_support import args, check, finish, stop_process
from swarm.log_frames import read_log

a = args()
URL = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304"
PORT, FOXGLOVE_PORT = 8785, 8786
AGENTS = range(1, 8)
t_start = time.monotonic()

view = subprocess.Popen([f"{a.bin}/swarm-view", "--lcm-url", URL, "--port", str(PORT), "--foxglove", str(FOXGLOVE_PORT)],
                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
lines = [view.stdout.readline() for _ in range(2)]
check(lines[0].startswith(f"swarm-view: Foxglove on ws://127.0.0.1:{FOXGLOVE_PORT}") and "swarm-view: http" in lines[1],
      f"swarm-view serves Foxglove: {''.join(lines).strip()!r}")

ws = connect(f"ws://127.0.0.1:{FOXGLOVE_PORT}", subprotocols=["foxglove.sdk.v1", "foxglove.websocket.v1"],
             max_size=2 ** 24)
check(ws.subprotocol == "foxglove.sdk.v1", f"subprotocol negotiated: {ws.subprotocol}")
out = os.path.join(a.out, "flight")
launch = subprocess.Popen([f"{a.bin}/swarm-launch", os.path.join(a.src, "config/scenarios/paper_free_space.yaml"),
                           "--mode", "lockstep", "--duration", "15", "--lcm-url", URL, "--out", out, "--quiet"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
channels, subscribed, received, ops = {}, {}, {}, set()
end = None
while end is None or time.monotonic() < end:
    if end is None and launch.poll() is not None:
        end = time.monotonic() + 1.0  # the last messages of the run
    try:
        msg = ws.recv(timeout=0.2)
    except TimeoutError:
        continue
    if isinstance(msg, str):
        m = json.loads(msg)
        ops.add(m["op"])
        if m["op"] == "status":  # the server's warnings and errors (a refused subscription)
            print(f"status from the server: {m}")
        if m["op"] == "advertise":
            subs = []
            for c in m["channels"]:
                channels[c["id"]] = c
                subscribed[len(subscribed) + 1] = c["id"]
                subs.append({"id": len(subscribed), "channelId": c["id"]})
            ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
    elif msg[0] == 0x01:  # message data: opcode, subscription id u32, log time u64 [ns], payload
        sub, log_time_ns = struct.unpack_from("<IQ", msg, 1)
        topic = channels[subscribed[sub]]["topic"]
        received.setdefault(topic, []).append((log_time_ns, json.loads(msg[13:])))
ws.close()
check(launch.returncode == 0, f"flight with the Foxglove bridge: swarm-launch exit {launch.returncode}")
check("serverInfo" in ops, f"server sent serverInfo (ops {sorted(ops)})")

topics = {c["topic"]: c for c in channels.values()}
want = {"/tf": "foxglove.FrameTransforms", "/scene": "foxglove.SceneUpdate", "/formation_error": "swarm.FormationError",
        **{f"/agent_{i}/pose": "foxglove.PoseInFrame" for i in AGENTS}}
check(all(t in topics and topics[t]["schemaName"] == s and topics[t]["encoding"] == "json"
          and topics[t]["schemaEncoding"] == "jsonschema" for t, s in want.items()),
      f"advertised {sorted(topics)} with their schemas and JSON encoding")

log = os.path.join(out, "swarm.lcmlog")
frames = read_log(log, channels={"SWARM_TICK", *(f"SWARM_POSE_{i}" for i in AGENTS)})
tick_times_ns = {int(u) * 1000 for u in frames["SWARM_TICK"]["utime"]}
logged = {i: {(r.p_W_0, r.p_W_1, r.p_W_2) for r in frames[f"SWARM_POSE_{i}"].itertuples()} for i in AGENTS}
for i in AGENTS:
    got = received.get(f"/agent_{i}/pose", [])
    positions = [tuple(m["pose"]["position"][k] for k in "xyz") for _, m in got]
    check(len(got) >= 3 and all(p in logged[i] for p in positions),
          f"/agent_{i}/pose: {len(got)} messages (>= 3), every position one the log has for agent {i}")
stamps = [t for msgs in received.values() for t, _ in msgs]
check(stamps and all(t in tick_times_ns for t in stamps),
      f"all {len(stamps)} messages stamped with a tick time of the run")
tf = received.get("/tf", [])
check(tf and all(len(m["transforms"]) == 7 for _, m in tf), f"/tf: {len(tf)} messages, each with the 7 agents' frames")
for topic in ("/scene", "/formation_error"):
    check(len(received.get(topic, [])) >= 3, f"{topic}: {len(received.get(topic, []))} messages (>= 3)")
err = [m["error_m"] for _, m in received.get("/formation_error", [])]
check(err and all(0 <= e < 5 for e in err), f"/formation_error.error_m in [0, 5) m: {err[-1] if err else None}")
moved = [m["pose"]["position"]["x"] for _, m in received.get("/agent_1/pose", [])]
check(len(moved) >= 2 and max(moved) - min(moved) > 1.0,
      f"the pilot moves on Foxglove: x from {min(moved, default=0):.2f} to {max(moved, default=0):.2f} m")

stop_process(view, "swarm-view --foxglove")

taken = socket.socket()  # a port no earlier connection of this test used
taken.bind(("127.0.0.1", FOXGLOVE_PORT + 10))
taken.listen()
for argv, why in [(["--log", log, "--foxglove", str(FOXGLOVE_PORT)], "live only"),
                  (["--lcm-url", URL, "--port", str(PORT), "--foxglove", str(FOXGLOVE_PORT + 10)],
                   "cannot start the Foxglove")]:
    r = subprocess.run([f"{a.bin}/swarm-view", *argv], capture_output=True, text=True, timeout=30)
    check(r.returncode == 2 and why in r.stderr, f"swarm-view {' '.join(argv[-2:])}: exit {r.returncode}, "
                                                 f"{r.stderr.strip()[-200:]!r}")
taken.close()
print(f"test took {time.monotonic() - t_start:.1f} s")
finish()
