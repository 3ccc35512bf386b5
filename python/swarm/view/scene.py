"""What the view shows at one moment, built from the latest message of each
channel. Messages are kept undecoded (a dict store per channel) and decoded
only when a frame is taken, at the view's frame rate: a burst of the run's
traffic costs the receiving thread a dict assignment per message, and what
the view cannot show is overwritten, never queued."""
import threading

import swarmmsg
from swarm import formation_target, types

FAILSAFE_MODES = {swarmmsg.drone_state_t.MODE_FAILSAFE_HOVER, swarmmsg.drone_state_t.MODE_FAILSAFE_LAND,
                  swarmmsg.drone_state_t.MODE_LANDED}
ROLE_NAMES = {0: "pilot", 1: "virtual", 2: "leader", 3: "follower"}
CHANNEL_PREFIXES = ("SWARM_POSE_", "SWARM_SENSE_")
CHANNELS = ("SWARM_AFFINE", "SWARM_RUN_INFO", "SWARM_TICK")
# The channels the view reads, as one LCM subscription regex.
CHANNEL_REGEX = "SWARM_(POSE|SENSE)_[0-9]+|" + "|".join(CHANNELS)


def wanted(channel):
    return channel in CHANNELS or channel.startswith(CHANNEL_PREFIXES)


class Scene:
    """The latest raw message per channel (thread-safe: the LCM thread feeds,
    the server takes frames). The target shown is the latest SWARM_AFFINE:
    the pilot's, or a successor's after the pilot failed."""

    def __init__(self):
        self._lock = threading.Lock()
        self._raw = {}
        self._info = None
        self.version = 0  # +1 per message fed: a frame is new when this moved

    def feed(self, channel, data):
        if not wanted(channel):
            return
        with self._lock:
            self._raw[channel] = data
            self.version += 1
            if channel == "SWARM_RUN_INFO" and self._info is None:
                self._info = types.decode(data)

    def info(self):
        with self._lock:
            return self._info

    def latest(self):
        """(run_info_t or None, {channel: newest raw message}): a copy."""
        with self._lock:
            return self._info, dict(self._raw)

    def frame(self):
        """The frame as a JSON-able dict (see the page's view.js), or None
        before the run's SWARM_RUN_INFO and first SWARM_TICK."""
        info, raw = self.latest()
        if info is None or "SWARM_TICK" not in raw:
            return None
        tick = types.decode(raw["SWARM_TICK"])
        roles = dict(zip(info.agent_id, info.role))
        agents, p_W, beams = [], {}, []
        for i in info.agent_id:
            pose = raw.get(f"SWARM_POSE_{i}")
            sense = raw.get(f"SWARM_SENSE_{i}")
            if pose is None:
                continue
            pose = types.decode(pose)
            p_W[i] = list(pose.p_W)
            agent = {"id": i, "role": ROLE_NAMES.get(roles.get(i, pose.role), "unknown"), "p": p_W[i],
                     "failsafe": False, "collided": False, "avoiding": bool(pose.flags & pose.FLAG_AVOIDING)}
            if sense is not None:
                sense = types.decode(sense)
                agent["failsafe"] = sense.state.mode in FAILSAFE_MODES
                agent["collided"] = bool(sense.state.collided)
                agent["q"] = list(sense.state.q_WB)
                beams.append(_beams(sense.scan))
            agents.append(agent)
        out = {"t_s": tick.utime * 1e-6, "tick": tick.tick, "running": bool(tick.running),
               "agents": agents, "beams": beams, "target": [], "error_m": None}
        affine = raw.get("SWARM_AFFINE")
        if affine is not None:
            affine = types.decode(affine)
            for i, r in zip(info.agent_id, info.nominal):
                t = formation_target.target(info, affine, r)
                if formation_target.dims(info) == 2:
                    t[2] = info.altitude_m  # a 2D shape is flown at the run's altitude
                out["target"].append({"id": i, "p": t})
            err = formation_target.formation_error(info, affine, p_W)
            out["error_m"] = err[0] if err else None
        return out


def _beams(scan):
    """A drone's range readings: the sensor origin and the beams' hit points
    (beams with no return or a dropout have nothing to draw)."""
    hits = [list(scan.hit_W[k]) for k in range(scan.num_beams) if scan.status[k] == scan.STATUS_HIT]
    return {"id": scan.drone_id, "o": list(scan.origin_W), "hits": hits, "n": scan.num_beams}


def run_description(info, obstacles):
    """What does not change during a run: sent once to each page."""
    return {"scenario": info.scenario_name, "dimension": int(info.dimension), "altitude_m": info.altitude_m,
            "duration_s": info.duration_s, "tolerance_m": info.tolerance_m,
            "agents": [{"id": i, "role": ROLE_NAMES.get(r, "unknown"), "radius_m": rad}
                       for i, r, rad in zip(info.agent_id, info.role, info.body_radius_m)],
            "edges": [list(e) for e in info.edge], "obstacles": obstacles}
