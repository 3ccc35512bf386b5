"""A run's log as a list of frames, played at any speed with pause and seek.
The log is read once through the same Scene as the live bus (so both show
the same thing); a frame is taken at each SWARM_TICK of a running simulation,
at most FRAME_RATE_HZ of simulated time."""
import asyncio
import bisect
import json

from swarm.log_events import events
from swarm.view import scene as scene_module
from swarm.view.scene import Scene

FRAME_RATE_HZ = 30.0  # [1/s] of simulated time: what a page can draw


class LogError(Exception):
    """The log cannot be played (the message says why)."""


def read_frames(path):
    """(run_info_t, [frame, ...] in time order)."""
    scene, frames, next_t = Scene(), [], None
    for event in events(path, LogError):
        scene.feed(event.channel, event.data)
        if event.channel != "SWARM_TICK":
            continue
        f = scene.frame()
        if f is None or (next_t is not None and f["t_s"] < next_t and f["running"]):
            continue
        frames.append(f)
        next_t = f["t_s"] + 1.0 / FRAME_RATE_HZ
    if scene.info() is None:
        raise LogError(f"{path}: no SWARM_RUN_INFO in the log (not a swarm run, or its start is missing)")
    if not frames:
        raise LogError(f"{path}: no SWARM_TICK with the agents' poses in the log")
    return scene.info(), frames


class Player:
    """Playback position over `frames`: t advances by speed x wall time while
    playing; seek jumps anywhere. The server calls advance(dt) and sends
    current() when its index changed."""

    def __init__(self, frames, speed=1.0):
        self.frames = frames
        self._times = [f["t_s"] for f in frames]
        self.t_s = self._times[0]
        self.speed = speed
        self.playing = True

    def advance(self, dt_wall_s):
        if self.playing:
            self.t_s = min(self.t_s + dt_wall_s * self.speed, self._times[-1])

    def seek(self, t_s):
        self.t_s = min(max(float(t_s), self._times[0]), self._times[-1])

    def index(self):
        return max(0, bisect.bisect_right(self._times, self.t_s) - 1)

    def current(self):
        return self.frames[self.index()]

    def status(self):
        return {"mode": "log", "playing": self.playing, "speed": self.speed, "t_s": self.t_s,
                "t0_s": self._times[0], "t1_s": self._times[-1]}


class LogFeed:
    """The server's source in log mode: the player's frame whenever its
    index or the playback status changed."""

    TICK_S = 1.0 / 60.0  # [s] of wall time between playback steps

    def __init__(self, info, frames, obstacles, speed):
        self.player = Player(frames, speed)
        self._description = scene_module.run_description(info, obstacles)
        self._changed = True

    def description(self):
        return self._description

    def command(self, cmd):
        kind = cmd["cmd"]
        if kind == "play":
            self.player.playing = True
        elif kind == "pause":
            self.player.playing = False
        elif kind == "seek":
            self.player.seek(cmd["t_s"])
        elif kind == "speed":
            speed = float(cmd["speed"])
            if not 0 < speed <= 1000:
                raise ValueError("speed must be in (0, 1000]")
            self.player.speed = speed
        else:
            raise ValueError(f"unknown command {kind!r}")
        self._changed = True

    async def run(self, frames):
        loop = asyncio.get_running_loop()
        last, shown = loop.time(), None
        while True:
            await asyncio.sleep(self.TICK_S)
            now = loop.time()
            self.player.advance(now - last)
            last = now
            index = self.player.index()
            if index == shown and not self._changed:
                continue
            shown, self._changed = index, False
            await frames.publish(json.dumps({"type": "frame", "status": self.player.status(),
                                             **self.player.current()}))
