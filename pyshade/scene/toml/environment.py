"""The [render] table's environment: "sky", or a table of faces / equirect / sky."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from ...errors import SceneError, did_you_mean
from ..model import Environment, Transform, check_environment, matrix3
from ..model.rules import VEC3, Text, rule_of
from ..texels import environment_faces
from .table import Table

FIELDS = ("sky", "size", "filter", "srgb")
# The one environment named by a string; anything else is a table.
NAMED = ("sky",)
TABLE_KEYS = ("faces", "equirect", "rotate", *FIELDS)


def _image(base_dir: Path) -> Callable[[str, str, Any], str]:
    def parse(source: str, key: str, value: Any) -> str:
        path = Path(Text().parse(source, key, value))
        path = path if path.is_absolute() else base_dir / path
        if not path.is_file():
            raise SceneError(source, key, f"image {str(path)!r} does not exist")
        return str(path)
    return parse


def _faces(base_dir: Path) -> Callable[[str, str, Any], tuple[str, ...]]:
    def parse(source: str, key: str, value: Any) -> tuple[str, ...]:
        names = rule_of(Environment, "faces").parse(source, key, value)
        return tuple(_image(base_dir)(source, f"{key}[{i}]", f) for i, f in enumerate(names))
    return parse


def environment(base_dir: Path) -> Callable[[str, str, Any], Environment]:
    """The parser of a [render] environment, image paths relative to ``base_dir``."""
    def parse(source: str, key: str, value: Any) -> Environment:
        if isinstance(value, str) and value not in NAMED:
            raise SceneError(source, key, f"unknown environment {value!r}"
                             f"{did_you_mean(value, NAMED)}", '"sky", or a table of '
                             + ", ".join(TABLE_KEYS))
        table = Table(source, key, {} if value == "sky" else value)
        unturned: tuple[float, ...] = (0.0, 0.0, 0.0)
        rotate = table.get("rotate", VEC3.parse, unturned)
        made = Environment(
            faces=table.get("faces", _faces(base_dir), None),
            equirect=table.get("equirect", _image(base_dir), None),
            orientation=matrix3(Transform(rotate=rotate).matrix()[:3, :3].T),  # type: ignore[arg-type]
            **{name: table.take(Environment, name) for name in FIELDS})
        table.finish()
        check_environment(made, source, key)
        try:
            environment_faces(made)
        except SceneError as exc:
            raise SceneError(source, key, f"{exc.key}: {exc.problem}") from None
        return made
    return parse
