"""The page's surface shading keys and a scene drawn in one shading model, for the browser
tests that press each key and hold the page to the twin of the scene so shaded."""

from __future__ import annotations

from dataclasses import replace

from pyshade.scene import Scene
from pyshade.scene.model.types import Shading
from pyshade.viewer.controls import SHADING_KEYS

# The viewer's keys that switch every object to a lit surface model (not the wireframe).
SURFACE_KEYS = {key: shading for key, shading in SHADING_KEYS.items() if shading != "wireframe"}


def shaded(scene: Scene, shading: Shading | str) -> Scene:
    """``scene`` with every object drawn in ``shading``."""
    return replace(scene, objects=tuple(replace(o, shading=shading)  # type: ignore[arg-type]
                                         for o in scene.objects))
