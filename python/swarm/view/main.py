"""swarm-view: the swarm in 3D in the browser, live from the LCM bus
(--lcm-url, the run's URL) or from a run's log (--log FILE, played at any
speed, with pause and seek). Serves http://HOST:PORT/ (the page, three.js)
and its WebSocket /ws. Reads SWARM_RUN_INFO, SWARM_TICK, SWARM_POSE_<i>,
SWARM_SENSE_<i> and SWARM_AFFINE; writes nothing to the bus. The obstacles
are the run's OctoMap (world.bt, through swarm-world --export-boxes).
--foxglove PORT also serves the live run to Foxglove (foxglove_live.py).
Exit 0 on SIGINT/SIGTERM, 2 on bad input."""
import argparse
import asyncio
import logging
import os
import signal
import sys

from swarm.view import obstacles as obstacles_module
from swarm.view.server import ViewServer


def _obstacles_of(a, warn):
    """info -> the obstacles for the page: the run's world.bt (or --world),
    the scenario's world YAML only when there is no .bt (obstacles.py)."""
    def find(info):
        if a.world:
            bt, missing = a.world, None
        else:
            bt, missing = obstacles_module.run_bt(info.world_path, a.log)
        out = obstacles_module.obstacles(bt, a.scenario or info.scenario_path, missing)
        for problem in (out["error"], out["note"]):
            if problem:
                warn(problem)
        what = {"octomap": f"{len(out['boxes'])} boxes from the OctoMap {out['path']}",
                "yaml": f"{len(out['shapes'])} shapes from the world YAML {out['path']}"
                        f" ({out['not_drawn']} generated, not drawn)"}.get(out["source"], "none")
        print(f"swarm-view: obstacles: {what}", flush=True)
        return out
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
    p.add_argument("--world", metavar="FILE.bt",
                   help="the OctoMap to draw (default: the run's world.bt, as SWARM_RUN_INFO names it, or next to --log)")
    p.add_argument("--foxglove", type=int, metavar="PORT",
                   help="live only: also serve the run to Foxglove on ws://HOST:PORT (foxglove-sdk's WebSocket server)")
    a = p.parse_args(argv)
    for name, port in (("--port", a.port), ("--foxglove", a.foxglove)):
        if port is not None and not 0 < port < 65536:
            p.error(f"{name} {port}: must be in 1..65535")
    if a.foxglove is not None and a.log:
        p.error("--foxglove: live only (a log opens in Foxglove as MCAP: swarm-export LOG --mcap OUT.mcap)")
    if a.foxglove is not None and a.foxglove == a.port:
        p.error(f"--foxglove {a.foxglove}: the page's --port already")
    if not 0 < a.speed <= 1000:
        p.error(f"--speed {a.speed}: must be in (0, 1000]")
    if a.log and not os.path.isfile(a.log):
        p.error(f"--log {a.log}: no such file")
    if a.scenario and not os.path.isfile(a.scenario):
        p.error(f"--scenario {a.scenario}: no such file")
    if a.world and not os.path.isfile(a.world):
        p.error(f"--world {a.world}: no such file")
    return a


def _source(a, warn):
    find = _obstacles_of(a, warn)
    if a.log:
        from swarm.view.log_source import LogFeed, read_frames
        info, frames = read_frames(a.log)
        return LogFeed(info, frames, find(info), a.speed), None
    from swarm.view.live_source import LiveFeed, LiveSource
    live = LiveSource(a.lcm_url)
    live.start()
    return LiveFeed(live, find), live


async def _serve(server, a, bridge):
    loop = asyncio.get_running_loop()
    stop = loop.create_future()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, lambda: stop.done() or stop.set_result(None))
    mode = f"log {a.log}" if a.log else f"live {a.lcm_url}"
    task = asyncio.create_task(bridge.run()) if bridge else None
    try:
        await server.serve(a.host, a.port, stop, lambda url: print(f"swarm-view: {url} ({mode})", flush=True))
    finally:
        if task:
            task.cancel()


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
    bridge = None
    try:
        if a.foxglove is not None:
            from swarm.view.foxglove_live import FoxgloveBridge, FoxgloveError
            try:
                bridge = FoxgloveBridge(live.scene, a.host, a.foxglove)
            except FoxgloveError as e:
                warn(str(e))
                return 2
            print(f"swarm-view: Foxglove on {bridge.url()} (foxglove-sdk WebSocket server)", flush=True)
        asyncio.run(_serve(ViewServer(source), a, bridge))
    except OSError as e:
        warn(f"cannot listen on {a.host}:{a.port} ({e.strerror or e})")
        return 2
    finally:
        if bridge is not None:
            bridge.stop()
        if live is not None:
            live.stop()
    print("swarm-view: stopped", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
