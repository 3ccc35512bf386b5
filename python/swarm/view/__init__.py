"""swarm-view: a live 3D view of a run in the browser (three.js), from the
LCM bus or from a log (see main.py), with the run's OctoMap (obstacles.py) and,
live, a Foxglove WebSocket server (foxglove_live.py)."""
