"""Every declared field rule with its scene-file key path: the table of the scene-model
guide (docs/scene-model.md), which a test holds to this list."""

from __future__ import annotations

from dataclasses import fields

from .camera import Camera
from .light import Light
from .material import Material
from .objects import SceneObject, Transform
from .scene import Scene
from .texture import Environment, Texture

# Where each part sits in a scene file; i and j stand for the object's and light's index.
PARTS: tuple[tuple[str, type], ...] = (
    ("camera", Camera),
    ("lights[j]", Light),
    ("objects[i]", SceneObject),
    ("objects[i].material", Material),
    ("objects[i].material.texture", Texture),
    ("objects[i].transform", Transform),
    ("render", Scene),
    ("render.environment", Environment),
)


def rule_rows() -> list[tuple[str, str]]:
    """(key path, what it accepts) for every field that declares a rule, part by part."""
    rows = []
    for prefix, cls in PARTS:
        for f in fields(cls):
            rule = f.metadata.get("rule")
            if rule is not None:
                rows.append((f"{prefix}.{f.metadata.get('key') or f.name}", rule.describe()))
    return rows
