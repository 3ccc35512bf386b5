"""The page and its WebSocket on one port (websockets' asyncio server):
GET / and /static/* serve the files in static/, /ws streams JSON messages
  {"type": "run", ...}    once per page: scenario, agents, edges, obstacles (scene.run_description)
  {"type": "frame", ...}  the newest frame (scene.Scene.frame) and the playback status
and takes playback commands from the page (log mode):
  {"cmd": "play"} {"cmd": "pause"} {"cmd": "seek", "t_s": T} {"cmd": "speed", "speed": S}."""
import asyncio
import json
import mimetypes
import os

from websockets.asyncio.server import serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Response

from swarm.view.broadcast import Latest

STATIC_DIR = os.path.join(os.path.dirname(__file__), "static")
mimetypes.add_type("text/javascript", ".js")


def _static(path):
    """A Response with the file at URL `path`, or 404 (nothing outside static/)."""
    rel = "index.html" if path in ("/", "/index.html") else path.split("?")[0].removeprefix("/static/")
    full = os.path.realpath(os.path.join(STATIC_DIR, rel))
    if not full.startswith(os.path.realpath(STATIC_DIR) + os.sep) or not os.path.isfile(full):
        return Response(404, "Not Found", Headers({"Content-Type": "text/plain"}), b"not found\n")
    with open(full, "rb") as f:
        body = f.read()
    ctype = mimetypes.guess_type(full)[0] or "application/octet-stream"
    return Response(200, "OK", Headers({"Content-Type": ctype, "Content-Length": str(len(body)),
                                        "Cache-Control": "no-cache"}), body)


class ViewServer:
    """Serves `source` (a source.Source: run(), description(), command())."""

    def __init__(self, source):
        self.source = source
        self.frames = Latest()

    def _process_request(self, connection, request):
        return None if request.path == "/ws" else _static(request.path)

    async def _page(self, ws):
        sender = asyncio.create_task(self._send(ws))
        try:
            async for text in ws:
                try:
                    self.source.command(json.loads(text))
                except (ValueError, TypeError, KeyError) as e:
                    await ws.send(json.dumps({"type": "error", "error": f"bad command {text!r}: {e}"}))
        except ConnectionClosed:
            pass
        finally:
            sender.cancel()

    async def _send(self, ws):
        seq, described = 0, False
        try:
            while True:
                seq, payload = await self.frames.after(seq)
                if not described:
                    run = self.source.description()
                    if run is None:
                        continue
                    await ws.send(json.dumps({"type": "run", **run}))
                    described = True
                await ws.send(payload)
        except ConnectionClosed:
            pass

    async def serve(self, host, port, stop, ready):
        """Serves until the future `stop` is done; calls ready(url) once listening."""
        async with serve(self._page, host, port, process_request=self._process_request,
                         max_size=2 ** 16, compression=None) as server:
            ready(f"http://{host}:{port}/")
            producer = asyncio.create_task(self.source.run(self.frames))
            await asyncio.wait([stop, producer], return_when=asyncio.FIRST_COMPLETED)
            producer.cancel()
            if producer.done() and not producer.cancelled() and producer.exception():
                raise producer.exception()
            server.close()
