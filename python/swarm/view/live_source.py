"""The live bus as a Scene: one LCM object and one thread that only stores
each message's bytes (scene.py). The view is a passive subscriber like the
logger: nobody waits for it, and what it cannot keep up with is dropped at
its own socket, never slowing the run."""
import asyncio
import json
import threading

import lcm

from swarm.view import scene as scene_module
from swarm.view.scene import CHANNEL_REGEX, Scene


class LiveSource:
    def __init__(self, lcm_url):
        try:
            self._lc = lcm.LCM(lcm_url)
        except (IOError, OSError, RuntimeError, ValueError) as e:
            raise ValueError(f"cannot open LCM at {lcm_url!r} ({e})")
        self.scene = Scene()
        self._lc.subscribe(CHANNEL_REGEX, self.scene.feed)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="lcm", daemon=True)

    def start(self):
        self._thread.start()

    def _run(self):
        while not self._stop.is_set():
            if self._lc.handle_timeout(100) < 0:
                break

    def stop(self):
        self._stop.set()
        self._thread.join(timeout=2.0)


FRAME_RATE_HZ = 30.0  # [1/s] frames taken for the pages


class LiveFeed:
    """The server's source in live mode: a frame at FRAME_RATE_HZ of wall time
    whenever a message arrived since the last one."""

    def __init__(self, live, obstacles_of):
        self.live = live
        self._obstacles_of = obstacles_of  # run_info_t -> obstacles for the page
        self._description = None

    def description(self):
        """None until the run's SWARM_RUN_INFO came and its world was read."""
        return self._description

    async def _describe(self):
        info = self.live.scene.info()
        if self._description is None and info is not None:
            # Exporting the run's world.bt takes a subprocess (~0.5 s for a
            # large forest): off the event loop, so the pages keep their frames.
            obstacles = await asyncio.to_thread(self._obstacles_of, info)
            self._description = scene_module.run_description(info, obstacles)

    def command(self, cmd):
        raise ValueError("live view: no playback commands")

    async def run(self, frames):
        seen = -1
        while True:
            await asyncio.sleep(1.0 / FRAME_RATE_HZ)
            version = self.live.scene.version
            if version == seen:
                continue
            seen = version
            await self._describe()
            f = self.live.scene.frame()
            if f is not None:
                await frames.publish(json.dumps({"type": "frame", "status": {"mode": "live"}, **f}))
