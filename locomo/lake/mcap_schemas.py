"""JSON schemas (jsonschema) of the MCAP topics the lake writes; Foxglove reads them by name.

  /joint_states  locomo.JointState          joint names, positions (rad), velocities (rad/s),
                                            efforts (N·m)
  /stability     locomo.Stability           named stability values (COM, ZMP, body gradient, ...)
  /tf            foxglove.FrameTransforms   link poses, the Foxglove schema's current fields
"""

from __future__ import annotations

from typing import Any

JOINT_STATES_TOPIC = "/joint_states"
STABILITY_TOPIC = "/stability"
TF_TOPIC = "/tf"

_TIME = {
    "type": "object",
    "title": "time",
    "properties": {
        "sec": {"type": "integer", "minimum": 0},
        "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999},
    },
    "required": ["sec", "nsec"],
}


def _number_array(description: str) -> dict[str, Any]:
    return {"type": "array", "items": {"type": "number"}, "description": description}


JOINT_STATE_SCHEMA: dict[str, Any] = {
    "title": "locomo.JointState",
    "description": "Joint states of one robot at one instant",
    "type": "object",
    "properties": {
        "timestamp": {**_TIME, "description": "Simulation time"},
        "name": {"type": "array", "items": {"type": "string"}, "description": "Joint names"},
        "position": _number_array("Joint angles, rad"),
        "velocity": _number_array("Joint velocities, rad/s (empty if not recorded)"),
        "effort": _number_array("Joint torques, N·m (empty if not recorded)"),
    },
    "required": ["timestamp", "name", "position", "velocity", "effort"],
}

STABILITY_SCHEMA: dict[str, Any] = {
    "title": "locomo.Stability",
    "description": "Stability values at one instant; names carry their unit (com_x_m, ...)",
    "type": "object",
    "properties": {"timestamp": {**_TIME, "description": "Simulation time"}},
    "additionalProperties": {"type": ["number", "null"]},
    "required": ["timestamp"],
}


def _vector3(description: str) -> dict[str, Any]:
    return _numbers("foxglove.Vector3", description, {axis: f"{axis}, m" for axis in "xyz"})


def _quaternion(description: str) -> dict[str, Any]:
    return _numbers("foxglove.Quaternion", description, {part: f"{part} value" for part in "xyzw"})


def _numbers(title: str, description: str, fields: dict[str, str]) -> dict[str, Any]:
    """An object of required number fields (field name -> its description)."""
    return {
        "title": title,
        "description": description,
        "type": "object",
        "properties": {name: {"type": "number", "description": text}
                       for name, text in fields.items()},
        "required": list(fields),
    }


# Field names follow the current foxglove.FrameTransform (translation + rotation, not the
# older nested `transform`), so Foxglove's 3D panel builds its frame tree from /tf.
FRAME_TRANSFORMS_SCHEMA: dict[str, Any] = {
    "title": "foxglove.FrameTransforms",
    "description": "An array of FrameTransform messages",
    "type": "object",
    "properties": {
        "transforms": {
            "type": "array",
            "description": "Array of transforms",
            "items": {
                "title": "foxglove.FrameTransform",
                "description": "Pose of a child frame in its parent frame",
                "type": "object",
                "properties": {
                    "timestamp": {**_TIME, "description": "Timestamp of transform"},
                    "parent_frame_id": {"type": "string", "description": "Parent frame"},
                    "child_frame_id": {"type": "string", "description": "Child frame"},
                    "translation": _vector3("Child origin in the parent frame, m"),
                    "rotation": _quaternion("Child orientation in the parent frame"),
                },
                "required": [
                    "timestamp",
                    "parent_frame_id",
                    "child_frame_id",
                    "translation",
                    "rotation",
                ],
            },
        }
    },
    "required": ["transforms"],
}
