"""The run's obstacles for the page: the OctoMap the simulator raycasts.

The simulator saves its world as the run's world.bt and names it in
run_info_t.world_path; `swarm-world FILE.bt --export-boxes -` (C++, OctoMap,
tools/world/box_export.hpp) turns its occupied cells into merged boxes, so a
seeded forest is drawn as the trunks the drones' rays hit. Only when the run
has no .bt (a run without a run folder, or a log whose world.bt is neither
where the run put it nor next to the log) are the world YAML's shapes drawn
(boxes, walls, spheres, cylinders as core/world/world_spec.cpp reads them; a
generated forest is then not drawn, counted in `not_drawn`). A .bt that is
there but cannot be read is an error on the page: nothing is drawn for the
world, the drones still are. The dict's `source` says which was used:
"octomap", "yaml" or "none"."""
import json
import os
import shutil
import subprocess

import yaml

EXPORT_TIMEOUT_S = 60.0  # [s] the shipped 0.5 M-voxel forest exports in ~0.5 s


class WorldError(Exception):
    """The scenario, its world file or the run's world.bt cannot be read (the message says why)."""


def _empty(source, path=None, error=None, note=None):
    return {"source": source, "path": path, "boxes": [], "shapes": [], "not_drawn": 0, "error": error, "note": note}


def world_tool():
    """The swarm-world program (the launcher build/bin/swarm-view sets SWARM_WORLD_TOOL)."""
    tool = os.environ.get("SWARM_WORLD_TOOL") or shutil.which("swarm-world")
    if not tool or not os.access(tool, os.X_OK):
        raise WorldError(f"no swarm-world program ({tool or 'SWARM_WORLD_TOOL unset, none on PATH'}) to read the .bt")
    return tool


def octomap_boxes(bt_path):
    """{"boxes": [[x0, y0, z0, x1, y1, z1], ...] [m], "resolution_m", "leaves", "voxels", "bounds_W"}
    of the .bt at `bt_path` (swarm-world --export-boxes)."""
    try:
        r = subprocess.run([world_tool(), bt_path, "--export-boxes", "-"], capture_output=True, text=True,
                           timeout=EXPORT_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        raise WorldError(f"{bt_path}: swarm-world did not export its boxes within {EXPORT_TIMEOUT_S:.0f} s")
    if r.returncode != 0:
        raise WorldError(r.stderr.strip().removeprefix("swarm-world: ") or f"swarm-world exit {r.returncode}")
    try:
        return json.loads(r.stdout)
    except ValueError as e:
        raise WorldError(f"{bt_path}: swarm-world wrote no JSON ({e})")


def _load(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError) as e:
        raise WorldError(f"{path}: {e}")


def world_path(scenario_path):
    """The world YAML a scenario names (relative to the scenario), or None."""
    scenario = _load(scenario_path).get("scenario", {})
    world = scenario.get("world")
    return os.path.normpath(os.path.join(os.path.dirname(scenario_path), world)) if world else None


def yaml_shapes(scenario_path):
    """(shapes, not drawn, world YAML path) of the world the scenario names."""
    path = world_path(scenario_path)
    if path is None:
        return [], 0, None
    world = _load(path).get("world", {})
    z_floor = float(  # a wall's default base: the world's floor, as the C++ loader
        world.get("bounds", {}).get("min", [0, 0, 0])[2])
    shapes, not_drawn = [], 0
    for o in world.get("obstacles", []) or []:
        kind = o.get("type")
        if kind == "box":
            shapes.append({"type": "box", "center": o["center"], "size": o["size"], "yaw_deg": o.get("yaw_deg", 0.0)})
        elif kind == "sphere":
            shapes.append({"type": "sphere", "center": o["center"], "radius": o["radius"]})
        elif kind == "cylinder":
            shapes.append({"type": "cylinder", "center": o["center"], "radius": o["radius"], "z": o["z"]})
        elif kind == "wall":
            shapes.append({"type": "wall", "from": o["from"], "to": o["to"], "thickness": o["thickness"],
                           "height": o["height"], "base_z": o.get("base_z", z_floor)})
        else:
            not_drawn += 1
    return shapes, not_drawn, path


def run_bt(world_path_named, log_path=None):
    """(the .bt to draw or None, why there is none): the run's world.bt where
    the simulator wrote it, else next to the log (a run folder that moved)."""
    if not world_path_named:
        return None, "the run names no world.bt"
    candidates = [world_path_named]
    beside_log = log_path and os.path.join(os.path.dirname(os.path.abspath(log_path)), "world.bt")
    if beside_log and beside_log != os.path.abspath(world_path_named):
        candidates.append(beside_log)
    for path in candidates:
        if os.path.isfile(path):
            return path, None
    return None, f"the run's {' or '.join(candidates)} not found"


def obstacles(bt_path, scenario_path, missing_bt=None):
    """The obstacles for the page from `bt_path` (the run's world.bt) or,
    when there is none, from the world YAML of `scenario_path`; `missing_bt`
    says why there is no .bt (the page's note). A bad .bt or YAML is `error`."""
    if bt_path:
        try:
            out = octomap_boxes(bt_path)
        except WorldError as e:
            return _empty("none", bt_path, f"cannot draw the run's OctoMap: {e}")
        return {**_empty("octomap", bt_path), **out, "source": "octomap", "path": bt_path}
    if not scenario_path:
        return _empty("none", note=missing_bt)
    if not os.path.isfile(scenario_path):
        return _empty("none", None, f"{scenario_path}: scenario not found from here (--scenario PATH names it)")
    try:
        shapes, not_drawn, path = yaml_shapes(scenario_path)
    except (WorldError, KeyError, TypeError, ValueError) as e:
        return _empty("none", None, f"no obstacles drawn: {e}")
    out = _empty("yaml" if path else "none", path, note=missing_bt if path else None)
    out.update(shapes=shapes, not_drawn=not_drawn)
    return out
