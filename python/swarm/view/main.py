"""swarm-view: the swarm in 3D in the browser, live from the LCM bus
(--lcm-url, the run's URL) or from a run's log (--log FILE, played at any
speed, with pause and seek). Serves http://HOST:PORT/ (the page, three.js)
and its WebSocket /ws. Reads SWARM_RUN_INFO, SWARM_TICK, SWARM_POSE_<i>,
SWARM_SENSE_<i> and SWARM_AFFINE; writes nothing to the bus.
Exit 0 on SIGINT/SIGTERM, 2 on bad input."""
import argparse
import asyncio
import logging
import os
import signal
import sys

from swarm.view import obstacles as obstacles_module
from swarm.view.server import ViewServer


def _obstacles_of(override, warn):
    def find(scenario_path):
        path = override or scenario_path
        if path and not os.path.isfile(path):
            warn(f"{path}: scenario not found from here, no obstacles drawn (--scenario PATH names it)")
            return {"shapes": [], "not_drawn": 0, "source": None, "error": f"{path}: not found"}
        try:
            return obstacles_module.obstacles(path)
        except (obstacles_module.WorldError, KeyError, TypeError, ValueError) as e:
            warn(f"no obstacles drawn: {e}")
            return {"shapes": [], "not_drawn": 0, "source": None, "error": str(e)}
    return find


def _parse(argv):
    p = argparse.ArgumentParser(prog="swarm-view", description=__doc__.split("\n")[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--lcm-url", help="live: the run's LCM URL (swarm-launch prints it: 'url ...')")
    src.add_argument("--log", metavar="FILE", help="play a run's log, e.g. runs/default/swarm.lcmlog")
    p.add_argument("--port", type=int, default=8765, help="HTTP and WebSocket port (default 8765)")
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this machine only)")
    p.add_argument("--speed", type=float, default=1.0, help="log playback speed, x real time (default 1)")
    p.add_argument("--scenario", help="the scenario file, when the run's own path does not resolve from here")
    a = p.parse_args(argv)
    if not 0 < a.port < 65536:
        p.error(f"--port {a.port}: must be in 1..65535")
    if not 0 < a.speed <= 1000:
        p.error(f"--speed {a.speed}: must be in (0, 1000]")
    if a.log and not os.path.isfile(a.log):
        p.error(f"--log {a.log}: no such file")
    if a.scenario and not os.path.isfile(a.scenario):
        p.error(f"--scenario {a.scenario}: no such file")
    return a


def _source(a, warn):
    find = _obstacles_of(a.scenario, warn)
    if a.log:
        from swarm.view.log_source import LogFeed, read_frames
        info, frames = read_frames(a.log)
        return LogFeed(info, frames, find(info.scenario_path), a.speed), None
    from swarm.view.live_source import LiveFeed, LiveSource
    live = LiveSource(a.lcm_url)
    live.start()
    return LiveFeed(live, find), live


async def _serve(server, a):
    loop = asyncio.get_running_loop()
    stop = loop.create_future()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, lambda: stop.done() or stop.set_result(None))
    mode = f"log {a.log}" if a.log else f"live {a.lcm_url}"
    await server.serve(a.host, a.port, stop, lambda url: print(f"swarm-view: {url} ({mode})", flush=True))


def main(argv=None):
    a = _parse(argv)
    # A page that goes away during the WebSocket handshake (a reload) is no
    # error of the view; websockets would log it with a traceback.
    logging.getLogger("websockets.server").setLevel(logging.CRITICAL)

    def warn(msg):
        print(f"swarm-view: {msg}", file=sys.stderr, flush=True)

    from swarm.view.log_source import LogError
    try:
        source, live = _source(a, warn)
    except (LogError, ValueError) as e:
        warn(str(e))
        return 2
    try:
        asyncio.run(_serve(ViewServer(source), a))
    except OSError as e:
        warn(f"cannot listen on {a.host}:{a.port} ({e.strerror or e})")
        return 2
    finally:
        if live is not None:
            live.stop()
    print("swarm-view: stopped", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
