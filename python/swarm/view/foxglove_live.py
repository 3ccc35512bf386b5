"""swarm-view --foxglove PORT: the live run on a Foxglove WebSocket server
(foxglove-sdk 0.30.3's: subprotocol foxglove.sdk.v1, with the
messages of foxglove.websocket.v1), with the topics and JSON
schemas of swarm-export's MCAP (mcap_export.tick_messages: /tf,
/agent_<i>/pose, /scene, /formation_error), so Foxglove shows a flight as
it happens the way it shows a recorded one (Open connection > Foxglove
WebSocket > ws://127.0.0.1:PORT).

It reads the view's Scene (the newest raw message per channel, stored by the
LCM thread) at FRAME_RATE_HZ of wall time and logs one tick's messages when
the simulator's tick moved: never every tick, never a queue of its own. The
SDK's server keeps a bounded backlog per client and drops the oldest message
when a client is slow (message_backlog_size), so nothing here waits for a
client and nothing waits for this."""
import asyncio

import foxglove

from swarm import foxglove_schemas, types
from swarm.mcap_export import tick_messages, topics

FRAME_RATE_HZ = 30.0       # [1/s] ticks sampled for Foxglove
BACKLOG_MESSAGES = 256     # per client: at 30 Hz x ~10 topics, under a second of data


class FoxgloveError(Exception):
    """The Foxglove server cannot start (the message says why)."""


class FoxgloveBridge:
    def __init__(self, scene, host, port):
        self._scene = scene
        try:
            self._server = foxglove.start_server(name="swarm-view", host=host, port=port,
                                                 message_backlog_size=BACKLOG_MESSAGES)
        except Exception as e:  # the SDK raises its own (Rust) error types
            raise FoxgloveError(f"cannot start the Foxglove server on {host}:{port} ({e})")
        self._host = host
        self._channels = {}
        self.logged = 0  # ticks logged

    def url(self):
        return f"ws://{self._host}:{self._server.port}"

    def _advertise(self, info):
        """All of the run's channels at once, before any message: a client
        subscribes to them while the first ticks are on their way."""
        for topic, schema in topics(info):
            self._channels[topic] = foxglove.Channel(
                topic, message_encoding="json",
                schema=foxglove.Schema(name=schema["title"], encoding="jsonschema",
                                       data=foxglove_schemas.encoded(schema)))

    def log_newest(self, last_tick):
        """Logs the newest tick's messages if it is past `last_tick`; returns the tick shown."""
        info, raw = self._scene.latest()
        if info is None or "SWARM_TICK" not in raw:
            return last_tick
        if not self._channels:
            self._advertise(info)
        tick = types.decode(raw["SWARM_TICK"])
        if tick.tick == last_tick:
            return last_tick
        poses, q_WB = {}, {}
        for i in info.agent_id:
            if f"SWARM_POSE_{i}" in raw:
                poses[i] = types.decode(raw[f"SWARM_POSE_{i}"])
            if f"SWARM_SENSE_{i}" in raw:
                q_WB[i] = tuple(types.decode(raw[f"SWARM_SENSE_{i}"]).state.q_WB)
        affine = types.decode(raw["SWARM_AFFINE"]) if "SWARM_AFFINE" in raw else None
        for topic, schema, message in tick_messages(info, tick.tick, tick.utime, poses, q_WB, affine):
            self._channels[topic].log(message, log_time=tick.utime * 1000)
        self.logged += 1
        return tick.tick

    async def run(self):
        last_tick = None
        while True:
            await asyncio.sleep(1.0 / FRAME_RATE_HZ)
            last_tick = self.log_newest(last_tick)

    def stop(self):
        self._server.stop()
