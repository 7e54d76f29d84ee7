"""The 3-D scene of the rig in Foxglove's schemas: the frames' transforms and
what is drawn in them, as JSON templates made once and filled each update."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any


@dataclass
class Geometry:
    """What the scene draws, in metres: from the scenario's robot and rig."""

    toe_m: float = 0.06
    heel_m: float = 0.06
    body_com_m: float = 0.275
    body_height_m: float = 0.55
    ankle_height_m: float = 0.0
    plate_length_m: float = 0.4
    pivot_x_m: float = 0.0

    @classmethod
    def of(cls, plan: Any) -> Geometry:
        """The drawing's figures from a run's plan (scenario.Plan): the rig's robot and plate."""
        r, p = plan.rig.robot, plan.rig.config.plate
        return cls(r.toe_m, r.heel_m, r.body_com_m, r.body_height_m, r.ankle_height_m, p.length_m, p.pivot_x_m)


_PLACEHOLDERS = {
    "sec": "%(sec)d",
    "nsec": "%(nsec)d",
    "plate_y": "%(plate_y).9g",
    "plate_w": "%(plate_w).9g",
    "body_y": "%(body_y).9g",
    "body_w": "%(body_w).9g",
    "toe_len": "%(toe_len).6g",
    "heel_len": "%(heel_len).6g",
}


def _scene_dicts(g: Geometry, v: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """/tf's and /upright/scene's messages for the values v (numbers, or
    placeholders when the templates are made)."""
    st = {"sec": v["sec"], "nsec": v["nsec"]}
    ident = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
    tfs = [
        (
            "world",
            "plate",
            {"x": g.pivot_x_m, "y": 0.0, "z": 0.0},
            {"x": 0.0, "y": v["plate_y"], "z": 0.0, "w": v["plate_w"]},
        ),
        ("plate", "foot", {"x": 0.0, "y": 0.0, "z": 0.01}, ident),
        (
            "foot",
            "body",
            {"x": 0.0, "y": 0.0, "z": g.ankle_height_m},
            {"x": 0.0, "y": v["body_y"], "z": 0.0, "w": v["body_w"]},
        ),
    ]
    tf = {
        "transforms": [
            {"timestamp": st, "parent_frame_id": p, "child_frame_id": c, "translation": tr, "rotation": rot}
            for p, c, tr, rot in tfs
        ]
    }

    def entity(frame: str, ident_: str, **prims: Any) -> dict[str, Any]:
        return {
            "timestamp": st,
            "frame_id": frame,
            "id": ident_,
            "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": True,
            "cubes": prims.get("cubes", []),
            "arrows": prims.get("arrows", []),
            "spheres": prims.get("spheres", []),
        }

    def box(cx: float, cz: float, sx: float, sz: float, rgb: tuple[float, float, float]) -> dict[str, Any]:
        return {
            "pose": {"position": {"x": cx, "y": 0.0, "z": cz}, "orientation": ident},
            "size": {"x": sx, "y": 0.05, "z": sz},
            "color": {"r": rgb[0], "g": rgb[1], "b": rgb[2], "a": 1.0},
        }

    up = {"x": 0.0, "y": -math.sqrt(0.5), "z": 0.0, "w": math.sqrt(0.5)}  # an arrow's +x turned to +z

    def arrow(x: float, length: Any) -> dict[str, Any]:
        return {
            "pose": {"position": {"x": x, "y": 0.0, "z": -0.01}, "orientation": up},
            "shaft_length": length,
            "shaft_diameter": 0.004,
            "head_length": 0.01,
            "head_diameter": 0.01,
            "color": {"r": 0.1, "g": 0.7, "b": 0.2, "a": 1.0},
        }

    ankle = {
        "pose": {"position": {"x": 0.0, "y": 0.0, "z": 0.0}, "orientation": ident},
        "size": {"x": 0.02, "y": 0.02, "z": 0.02},
        "color": {"r": 0.1, "g": 0.1, "b": 0.1, "a": 1.0},
    }
    scene = {
        "deletions": [],
        "entities": [
            entity("plate", "plate", cubes=[box(0.0, -0.005, g.plate_length_m, 0.01, (0.5, 0.5, 0.5))]),
            entity(
                "foot", "foot", cubes=[box((g.toe_m - g.heel_m) / 2, 0.01, g.toe_m + g.heel_m, 0.02, (0.2, 0.3, 0.8))]
            ),
            entity("body", "body", cubes=[box(0.0, g.body_height_m / 2, 0.03, g.body_height_m, (0.9, 0.5, 0.1))]),
            entity("body", "ankle", spheres=[ankle]),
            entity("foot", "f_toe", arrows=[arrow(g.toe_m, v["toe_len"])]),
            entity("foot", "f_heel", arrows=[arrow(-g.heel_m, v["heel_len"])]),
        ],
    }
    return tf, scene


def _templates(g: Geometry) -> tuple[str, str]:
    """The two messages as %-templates over _PLACEHOLDERS."""
    marks = {k: f"@@{k}@@" for k in _PLACEHOLDERS}
    out = []
    for d in _scene_dicts(g, marks):
        s = json.dumps(d, separators=(",", ":")).replace("%", "%%")
        for k, fmt in _PLACEHOLDERS.items():
            s = s.replace(f'"@@{k}@@"', fmt)
        out.append(s)
    return out[0], out[1]
