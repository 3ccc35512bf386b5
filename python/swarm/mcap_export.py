"""A run's LCM log as MCAP that Foxglove opens (swarm-export LOG --mcap OUT).

Topics (JSON encoding, schemas in foxglove_schemas.py), one message per
control tick k at log time t_k (simulated time, ns):
  /tf                 foxglove.FrameTransforms  world -> agent_<i> for every agent
  /agent_<i>/pose     foxglove.PoseInFrame      agent i's position (and attitude, physical drones) in world
  /scene              foxglove.SceneUpdate      a sphere per agent coloured by role (virtual leaders as
                                                ghosts), the graph's edges as lines
  /formation_error    swarm.FormationError      || p - p* || over the followers [m] (2D: horizontal),
                                                as swarm-report computes it, and per follower
World frame: ENU, metres (docs/CONVENTIONS.md). Positions come from
SWARM_POSE_<i> (every agent publishes one per tick), attitudes from the
simulator's SWARM_SENSE_<i>, the formation from SWARM_RUN_INFO and the
target from SWARM_AFFINE.
"""
import json

from mcap.writer import Writer

import swarmmsg
from swarm import foxglove_schemas as fs
from swarm import formation_target
from swarm import types
from swarm.log_events import events

ROLE_NAMES = {0: "pilot", 1: "virtual", 2: "leader", 3: "follower"}
ROLE_COLORS = {0: (0.9, 0.1, 0.1, 1.0), 1: (0.1, 0.8, 0.2, 0.35), 2: (1.0, 0.6, 0.0, 1.0), 3: (0.1, 0.3, 0.9, 1.0)}
VIRTUAL_DIAMETER_M = 0.3  # a virtual leader has no body: a small ghost


class ExportError(Exception):
    """The log cannot be exported (the message says why)."""


class Run:
    """What the export needs from the log, by tick."""

    def __init__(self):
        self.info = None       # run_info_t
        self.ticks = {}        # tick -> utime, ticks the simulator ran (running == 1)
        self.poses = {}        # tick -> {agent id: agent_pose_t}
        self.q_WB = {}         # tick -> {drone id: (w, x, y, z)}
        self.affine = {}       # tick -> affine_t (the pilot's when several agents sent one)


def read_run(log_path):
    run = Run()
    for event in events(log_path, ExportError):
        msg = types.decode(event.data)
        if isinstance(msg, swarmmsg.run_info_t) and run.info is None:
            run.info = msg
        elif isinstance(msg, swarmmsg.sim_tick_t) and msg.running:
            run.ticks[msg.tick] = msg.utime
        elif isinstance(msg, swarmmsg.agent_pose_t) and event.channel == f"SWARM_POSE_{msg.agent_id}":
            run.poses.setdefault(msg.tick, {})[msg.agent_id] = msg
        elif isinstance(msg, swarmmsg.drone_sense_t):
            run.q_WB.setdefault(msg.tick, {})[msg.drone_id] = tuple(msg.state.q_WB)
        elif isinstance(msg, swarmmsg.affine_t):
            best = run.affine.get(msg.tick)
            if best is None or _affine_rank(run, msg) < _affine_rank(run, best):
                run.affine[msg.tick] = msg
    if run.info is None:
        raise ExportError(f"{log_path}: no SWARM_RUN_INFO in the log (not a swarm run, or its start is missing)")
    if not run.ticks:
        raise ExportError(f"{log_path}: no SWARM_TICK of a running simulation in the log")
    return run


def _affine_rank(run, msg):
    """0 for the pilot's parameters, 1 for anyone else's (a successor's)."""
    if run.info is None:
        return 1
    roles = dict(zip(run.info.agent_id, run.info.role))
    return 0 if roles.get(msg.source_id) == swarmmsg.agent_pose_t.ROLE_PILOT else 1


def _time(utime):
    return {"sec": utime // 1_000_000, "nsec": (utime % 1_000_000) * 1000}


def _vec(p):
    return {"x": float(p[0]), "y": float(p[1]), "z": float(p[2])}


def _quat(q):
    return {"w": float(q[0]), "x": float(q[1]), "y": float(q[2]), "z": float(q[3])}


def _formation_error(info, affine, poses):
    """(stacked error [m], {follower id: error [m]}), or None without the
    parameters or a follower's pose (formation_target.py)."""
    if affine is None:
        return None
    return formation_target.formation_error(info, affine, {i: p.p_W for i, p in poses.items()})


def _scene(info, utime, poses):
    radius = dict(zip(info.agent_id, info.body_radius_m))
    roles = dict(zip(info.agent_id, info.role))
    entities = []
    for i, pose in sorted(poses.items()):
        d = 2 * radius.get(i, 0.0) or VIRTUAL_DIAMETER_M
        r, g, b, alpha = ROLE_COLORS.get(roles.get(i, pose.role), (0.5, 0.5, 0.5, 1.0))
        entities.append({"timestamp": _time(utime), "frame_id": "world", "id": f"agent_{i}", "frame_locked": False,
                         "spheres": [{"pose": {"position": _vec(pose.p_W), "orientation": _quat((1, 0, 0, 0))},
                                      "size": _vec((d, d, d)), "color": {"r": r, "g": g, "b": b, "a": alpha}}]})
    edges = [(e[0], e[1]) for e in info.edge if e[0] in poses and e[1] in poses]
    points = [_vec(poses[k].p_W) for edge in edges for k in edge]
    entities.append({"timestamp": _time(utime), "frame_id": "world", "id": "graph", "frame_locked": False,
                     "lines": [{"type": 2, "pose": {"position": _vec((0, 0, 0)), "orientation": _quat((1, 0, 0, 0))},
                                "thickness": 0.03, "scale_invariant": False, "points": points,
                                "color": {"r": 0.6, "g": 0.6, "b": 0.6, "a": 1.0}}]})  # 2: LINE_LIST
    return {"entities": entities}


def topics(info):
    """[(topic, schema), ...]: every topic tick_messages writes for the run."""
    return [(f"/agent_{i}/pose", fs.POSE_IN_FRAME) for i in info.agent_id] + [
        ("/tf", fs.FRAME_TRANSFORMS), ("/scene", fs.SCENE_UPDATE), ("/formation_error", fs.FORMATION_ERROR)]


def tick_messages(info, tick, utime, poses, q_WB, affine):
    """[(topic, schema, message), ...] of one tick (the module's topics) from
    the run's description, the agents' poses {id: agent_pose_t}, the drones'
    attitudes {id: (w, x, y, z)} and the affine parameters (or None). Shared
    by the MCAP export and the live Foxglove bridge (swarm-view --foxglove)."""
    stamp, out, transforms = _time(utime), [], []
    for i, pose in sorted(poses.items()):
        q = q_WB.get(i, (1.0, 0.0, 0.0, 0.0))
        transforms.append({"timestamp": stamp, "parent_frame_id": "world", "child_frame_id": f"agent_{i}",
                           "translation": _vec(pose.p_W), "rotation": _quat(q)})
        out.append((f"/agent_{i}/pose", fs.POSE_IN_FRAME,
                    {"timestamp": stamp, "frame_id": "world", "pose": {"position": _vec(pose.p_W), "orientation": _quat(q)}}))
    if transforms:
        out.append(("/tf", fs.FRAME_TRANSFORMS, {"transforms": transforms}))
        out.append(("/scene", fs.SCENE_UPDATE, _scene(info, utime, poses)))
    err = _formation_error(info, affine, poses)
    if err is not None:
        out.append(("/formation_error", fs.FORMATION_ERROR,
                    {"timestamp": stamp, "tick": tick, "error_m": err[0], "follower_error_m": err[1]}))
    return out


def export(log_path, mcap_path):
    """Writes the run at `log_path` to `mcap_path`; returns {topic: messages written}."""
    run = read_run(log_path)
    counts = {}
    with open(mcap_path, "wb") as f:
        w = Writer(f)
        w.start(profile="", library="swarm-export")
        channels = {}

        def channel(topic, schema):
            if topic not in channels:
                sid = w.register_schema(name=schema["title"], encoding="jsonschema", data=fs.encoded(schema))
                channels[topic] = w.register_channel(topic=topic, message_encoding="json", schema_id=sid)
            return channels[topic]

        def put(topic, schema, t_ns, message):
            w.add_message(channel_id=channel(topic, schema), log_time=t_ns, publish_time=t_ns,
                          data=json.dumps(message, separators=(",", ":")).encode(), sequence=counts.get(topic, 0))
            counts[topic] = counts.get(topic, 0) + 1

        for tick in sorted(run.ticks):
            messages = tick_messages(run.info, tick, run.ticks[tick], run.poses.get(tick, {}),
                                     run.q_WB.get(tick, {}), run.affine.get(tick))
            for topic, schema, message in messages:
                put(topic, schema, run.ticks[tick] * 1000, message)
        w.finish()
    return counts
