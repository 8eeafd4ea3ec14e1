"""The combined grid of knobs a scene is measured over, pruned where a knob cannot change
the image.

Every combination of the knobs that matter for the scene is one setting: shading model x
tessellation x specular model x MSAA x render target, times shadow-map size x PCF kernel
when a light casts shadows, times texture filter when an object is textured. A knob is
left out (and not named in the rows) where it cannot change the image:

- tessellation when the scene has no built-in sphere or torus (a cube's and a plane's
  geometry is exact at any tessellation; a plane's segments still change what Gouraud and
  flat shading light per vertex, but they are not a knob here: the scene's own are kept);
- specular model when no object has a specular colour or no light a specular intensity
  (where objects mix Phong and Blinn, the scene's own mix is a third level);
- shadow-map size and PCF when no light casts shadows;
- texture filter when no object is textured;
- MSAA levels above what the driver offers.

``levels(full=False)`` is the default grid (what ``pyshade bench`` and ``--max-error``
measure); ``full=True`` adds the extreme tessellations, MSAA 2 and 8, the float render
targets RGBA16F and RGBA32F, and more shadow-map sizes and kernels.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

from ..render.renderer import OutputType
from ..scene import Scene, Shading, TextureFilter
from .setting import Setting, SpecularModel

SHADINGS: tuple[Shading, ...] = ("flat", "gouraud", "phong")
SPECULAR_MODELS: tuple[SpecularModel, ...] = ("phong", "blinn")
TEXTURE_FILTERS: tuple[TextureFilter, ...] = ("nearest", "bilinear", "trilinear")


@dataclass(frozen=True)
class Levels:
    """The values each knob takes; an empty tuple leaves the knob at the scene's."""

    shading: tuple[Shading, ...]
    segments: tuple[tuple[int, int], ...]
    specular_model: tuple[SpecularModel, ...]
    samples: tuple[int, ...]
    dtype: tuple[OutputType, ...]
    shadow_map_size: tuple[int, ...]
    shadow_pcf: tuple[int, ...]
    texture_filter: tuple[TextureFilter, ...]

    def count(self) -> int:
        """The number of settings in the grid: the product of the knobs' level counts."""
        total = 1
        for values in vars(self).values():
            total *= max(len(values), 1)
        return total


def curved(scene: Scene) -> bool:
    """Whether a built-in sphere or torus (whose tessellation is a knob) is in the scene."""
    return any(o.mesh.shape is not None and o.mesh.shape.kind in ("sphere", "torus")
               for o in scene.objects)


def has_specular(scene: Scene) -> bool:
    """Whether any highlight can show: an object with rho_s and a light with Ls."""
    return (any(max(o.material.specular) > 0 for o in scene.objects)
            and any(max(light.specular) > 0 for light in scene.directed_lights()))


def specular_models(scene: Scene) -> tuple[SpecularModel, ...]:
    """Phong and Blinn for every object, and the scene's own where it mixes them."""
    if not has_specular(scene):
        return ()
    mixed = len({o.material.specular_model for o in scene.objects}) > 1
    return (*SPECULAR_MODELS, "scene") if mixed else SPECULAR_MODELS


def levels(scene: Scene, max_samples: int, *, full: bool = False) -> Levels:
    """The knobs that can change this scene's image and the values each takes."""
    shadows = any(light.casts_shadows for light in scene.lights)
    textured = any(o.material.texture is not None for o in scene.objects)
    tessellations = ((8, 4), (16, 8), (32, 16), (64, 32), (128, 64), (256, 128)) if full \
        else ((16, 8), (32, 16), (64, 32), (128, 64))
    samples = (0, 2, 4, 8) if full else (0, 4)
    return Levels(
        shading=SHADINGS,
        segments=tessellations if curved(scene) else (),
        specular_model=specular_models(scene),
        samples=tuple(n for n in samples if n <= max_samples),
        dtype=("uint8", "float16", "float32") if full else ("uint8",),
        shadow_map_size=((256, 512, 1024, 2048) if full else (512, 2048)) if shadows else (),
        shadow_pcf=((1, 3, 5, 7) if full else (1, 3)) if shadows else (),
        texture_filter=TEXTURE_FILTERS if textured else (),
    )


def grid(scene: Scene, max_samples: int, *, full: bool = False) -> list[Setting]:
    """Every combination of :func:`levels`, each a :class:`Setting` naming all its knobs."""
    knobs = levels(scene, max_samples, full=full)
    axes: dict[str, tuple[Any, ...]] = {name: values or (None,)
                                        for name, values in vars(knobs).items()}
    return [Setting(**dict(zip(axes, values, strict=True)))
            for values in itertools.product(*axes.values())]
