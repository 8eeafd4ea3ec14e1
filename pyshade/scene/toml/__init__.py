"""Scene files: TOML read with :mod:`tomllib` into the scene model (:mod:`pyshade.scene.model`).

The reader owns what only a file has: TOML's types, unknown keys (with a did-you-mean),
required keys, paths relative to the file, shorthand forms (``material = "gold"``,
``texture = "checker"``, a grey as one number) and built-in shapes' parameters. Each
field's range or choices come from the model's declaration, and every part and then the
whole scene go through the model's checks, so a file and a scene built in code break a
rule with the same :class:`~pyshade.errors.SceneError`.
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ...errors import SceneError
from ..model import Scene, SceneObject, validate
from ..model.rules import SIZE, rule_of
from ..model.types import GL21_SHADING
from .camera import cameras
from .environment import environment
from .light import gl21, light
from .objects import objects
from .table import Table, array_of_tables

SETTINGS = ("background", "two_sided", "gated_specular", "achromatic", "separate_specular",
            "output_encoding")


def parse_size(source: str, key: str, value: Any) -> tuple[int, int]:
    """An image size [width, height], each 1..16384 pixels."""
    return SIZE.parse(source, key, value)


def scene_from_dict(data: Mapping[str, Any], source: str = "<dict>",
                    base_dir: str | Path = ".") -> Scene:
    """Build and validate a :class:`Scene` from the TOML structure (a dict)."""
    top = Table(source, "", data)
    base = Path(base_dir)
    camera, more_cameras = cameras(source, top)
    no_tables: list[Any] = []
    settings = Table(source, "render", top.data.get("render", {}))
    lighting = settings.take(Scene, "lighting")
    is_gl21 = lighting == "gl21"
    # [render] shading: every object's default, a choice of SceneObject.shading's.
    default_shading: Any = settings.get("shading", rule_of(SceneObject, "shading").parse,
                                        "gouraud" if is_gl21 else "phong")
    if is_gl21 and default_shading not in GL21_SHADING:
        # Blamed here, where it was written, not on the objects that inherit it.
        raise SceneError(source, "render.shading", f"is {default_shading!r}; lighting = "
                         "\"gl21\" reproduces fixed-function Gouraud shading (glShadeModel "
                         "GL_SMOOTH) and GL_FLAT", ", ".join(GL21_SHADING))
    parse_light = gl21 if is_gl21 else light
    lights = tuple(parse_light(source, i, item) for i, item in
                   enumerate(top.get("lights", array_of_tables, no_tables)))
    parts = tuple(obj for i, item in enumerate(top.get("objects", array_of_tables, no_tables))
                  for obj in objects(source, i, item, base, default_shading, is_gl21))
    if not parts:
        raise SceneError(source, "objects", "the scene has no objects; add an [[objects]] table")
    scene = Scene(
        camera=camera, cameras=more_cameras, lights=lights, objects=parts, lighting=lighting,
        # GL_LIGHT_MODEL_AMBIENT and GL_LIGHT_MODEL_LOCAL_VIEWER default to (0.2, 0.2,
        # 0.2) and false in GL; pyshade's own lighting defaults to none and local.
        global_ambient=settings.take(Scene, "global_ambient",
                                     (0.2, 0.2, 0.2) if is_gl21 else (0.0, 0.0, 0.0)),
        viewer=settings.take(Scene, "viewer", "infinite" if is_gl21 else "local"),
        environment=settings.get("environment", environment(base), None),
        source=source,
        **{name: settings.take(Scene, name) for name in SETTINGS},
    )
    settings.finish()
    validate(scene)
    top.finish(allowed_extra=("camera", "cameras", "render"))
    return scene


def load_scene(path: str | Path) -> Scene:
    """Read and validate a TOML scene file; mesh paths are relative to the file."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise SceneError(str(path), "<file>", f"cannot be read: {exc.strerror or exc}") from None
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise SceneError(str(path), "<file>", f"is not UTF-8 text ({exc.reason})") from None
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(str(path), "<toml>", f"is not valid TOML: {exc}") from None
    return scene_from_dict(data, source=str(path), base_dir=path.parent)


__all__ = ["load_scene", "parse_size", "scene_from_dict"]
