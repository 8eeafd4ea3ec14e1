"""Textures as arguments of a GLSL function under test: NumPy images uploaded as float32
textures with the filter, wrap and mipmaps a test asks for.

One texture serves every row (a sampler is a uniform); the rows vary what is sampled
(their coordinates). Shapes: ``sampler2D`` (H, W) or (H, W, C) with C in 1-4;
``samplerCube`` (6, S, S) or (6, S, S, C), faces in GL's order +x, -x, +y, -y, +z, -z;
``sampler2DShadow`` (H, W) depths in [0, 1], compared with ``LEQUAL`` (the lookup is 1
where the reference depth r <= the stored depth).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import moderngl
import numpy as np
import numpy.typing as npt

from .types import GlslTypeError

SAMPLERS = ("sampler2D", "samplerCube", "sampler2DShadow")
Filter = Literal["nearest", "bilinear", "trilinear"]
Wrap = Literal["repeat", "clamp"]
_FILTERS = {"nearest": (moderngl.NEAREST, moderngl.NEAREST),
            "bilinear": (moderngl.LINEAR, moderngl.LINEAR),
            "trilinear": (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)}


@dataclass(frozen=True, eq=False)
class GlslTexture:
    """A NumPy image for a sampler argument. ``filter``: nearest, bilinear or trilinear
    (trilinear needs ``mipmaps``, built by glGenerateMipmap: 2 x 2 box filtering);
    ``wrap``: repeat or clamp (to the edge) on both axes. GL's mirrored repeat is not
    offered: fold the coordinate in GLSL as pyshade's sample_texture does."""

    image: npt.ArrayLike
    filter: Filter = "nearest"
    wrap: Wrap = "clamp"
    mipmaps: bool = False


def as_texture(value: object, what: str) -> GlslTexture:
    """A sampler argument's value: a GlslTexture, or a bare array with the defaults."""
    texture = value if isinstance(value, GlslTexture) else GlslTexture(value)  # type: ignore[arg-type]
    if texture.filter not in _FILTERS:
        raise GlslTypeError(f"{what}: filter must be one of {sorted(_FILTERS)}, got "
                            f"{texture.filter!r}")
    if texture.wrap not in ("repeat", "clamp"):
        raise GlslTypeError(f"{what}: wrap must be 'repeat' or 'clamp', got {texture.wrap!r} "
                            "(mirrored repeat: fold the coordinate in GLSL, 1 - |mod(st, 2) - 1|,"
                            " and clamp)")
    if texture.filter == "trilinear" and not texture.mipmaps:
        raise GlslTypeError(f"{what}: trilinear filtering reads mipmaps; pass mipmaps=True")
    return texture


def upload(ctx: moderngl.Context, sampler: str, texture: GlslTexture, what: str
           ) -> moderngl.Texture | moderngl.TextureCube:
    """The GL texture of ``texture`` for a ``sampler`` argument (the caller releases it)."""
    image = np.asarray(texture.image, np.float32)
    made: moderngl.Texture | moderngl.TextureCube
    if sampler == "sampler2DShadow":
        if image.ndim != 2:
            raise GlslTypeError(f"{what}: sampler2DShadow takes an (H, W) array of depths, got "
                                f"{image.shape}")
        made = ctx.depth_texture(image.shape[::-1], np.ascontiguousarray(image).tobytes())
        made.compare_func = "<="
    elif sampler == "samplerCube":
        if image.ndim == 3:
            image = image[..., None]
        if image.ndim != 4 or image.shape[0] != 6 or image.shape[1] != image.shape[2] \
                or not 1 <= image.shape[3] <= 4:
            raise GlslTypeError(f"{what}: samplerCube takes (6, S, S) or (6, S, S, C) faces "
                                f"(+x, -x, +y, -y, +z, -z), got {image.shape}")
        size, components = image.shape[1], image.shape[3]
        made = ctx.texture_cube((size, size), components,
                                np.ascontiguousarray(image).tobytes(), dtype="f4")
    else:
        if image.ndim == 2:
            image = image[..., None]
        if image.ndim != 3 or not 1 <= image.shape[2] <= 4:
            raise GlslTypeError(f"{what}: sampler2D takes an (H, W) or (H, W, C) image with "
                                f"C in 1-4, got {image.shape}")
        made = ctx.texture((image.shape[1], image.shape[0]), image.shape[2],
                           np.ascontiguousarray(image).tobytes(), dtype="f4")
    if texture.mipmaps:
        made.build_mipmaps()
    made.filter = _FILTERS[texture.filter]
    if isinstance(made, moderngl.Texture):
        made.repeat_x = made.repeat_y = texture.wrap == "repeat"
    return made
