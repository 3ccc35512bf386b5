"""JSON schemas of the Foxglove messages swarm-export writes, built from
their parts (Foxglove recognises a topic's type by the schema's name, e.g.
foxglove.FrameTransforms, and reads the JSON fields named here; the full
definitions: https://docs.foxglove.dev/docs/visualization/message-schemas).
Only the fields the export fills are listed."""
import json


def _object(title, **properties):
    return {"title": title, "type": "object", "properties": properties}


_NUMBER = {"type": "number"}
_STRING = {"type": "string"}
TIME = _object("time", sec={"type": "integer", "minimum": 0}, nsec={"type": "integer", "minimum": 0, "maximum": 999999999})
VECTOR3 = _object("foxglove.Vector3", x=_NUMBER, y=_NUMBER, z=_NUMBER)
QUATERNION = _object("foxglove.Quaternion", x=_NUMBER, y=_NUMBER, z=_NUMBER, w=_NUMBER)
POSE = _object("foxglove.Pose", position=VECTOR3, orientation=QUATERNION)
COLOR = _object("foxglove.Color", r=_NUMBER, g=_NUMBER, b=_NUMBER, a=_NUMBER)

FRAME_TRANSFORM = _object("foxglove.FrameTransform", timestamp=TIME, parent_frame_id=_STRING, child_frame_id=_STRING,
                          translation=VECTOR3, rotation=QUATERNION)
FRAME_TRANSFORMS = _object("foxglove.FrameTransforms", transforms={"type": "array", "items": FRAME_TRANSFORM})
POSE_IN_FRAME = _object("foxglove.PoseInFrame", timestamp=TIME, frame_id=_STRING, pose=POSE)
SPHERE = _object("foxglove.SpherePrimitive", pose=POSE, size=VECTOR3, color=COLOR)
LINE = _object("foxglove.LinePrimitive", type={"type": "integer"}, pose=POSE, thickness=_NUMBER,
               scale_invariant={"type": "boolean"}, points={"type": "array", "items": VECTOR3}, color=COLOR)
SCENE_ENTITY = _object("foxglove.SceneEntity", timestamp=TIME, frame_id=_STRING, id=_STRING,
                       frame_locked={"type": "boolean"}, spheres={"type": "array", "items": SPHERE},
                       lines={"type": "array", "items": LINE})
SCENE_UPDATE = _object("foxglove.SceneUpdate", entities={"type": "array", "items": SCENE_ENTITY})
# The project's own topic: one row per tick, for the Plot panel.
FORMATION_ERROR = _object("swarm.FormationError", timestamp=TIME, tick={"type": "integer"}, error_m=_NUMBER,
                          follower_error_m={"type": "object", "additionalProperties": _NUMBER})


def encoded(schema):
    """The schema as the bytes an MCAP Schema record holds."""
    return json.dumps(schema, separators=(",", ":")).encode()
