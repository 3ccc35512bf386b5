"""swarm-view: a live 3D view of a run in the browser (three.js), from the
LCM bus or from a log (see main.py)."""
