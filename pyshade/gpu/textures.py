"""Textures on the GPU: material images (least recently used evicted), environment cube
maps (oldest evicted) and the blank texture that stands in for an unbound sampler.

Images (files, or encoded bytes embedded in a model) go up as their 8-bit texels, in an
sRGB format when the texture is sRGB so the GPU decodes them (before filtering, as GL
specifies); procedural checkers go up as float32 texels.
"""

from __future__ import annotations

import moderngl
import numpy as np
import numpy.typing as npt

from ..scene import Environment, Texture
from ..scene.texels import environment_faces, texture_texels
from .registry import Cache, Registry
from .units import MAP_UNITS

GL_SRGB8_ALPHA8 = 0x8C43
_BLANK = "blank"


def _release(texture: moderngl.Texture | moderngl.TextureCube) -> None:
    texture.release()


def _release_cube(cube: moderngl.TextureCube) -> None:
    cube.release()


def texture_bytes(texture: moderngl.Texture | moderngl.TextureCube, faces: int = 1) -> int:
    """GPU bytes of a texture's levels: width x height x components x component size per
    level (each level halves both sides, to 1 x 1), per face."""
    width, height = texture.size
    itemsize = {"f1": 1, "f2": 2, "f4": 4}[texture.dtype]
    levels = 1 + (int(np.log2(max(width, height))) if texture.filter[0] in (
        moderngl.LINEAR_MIPMAP_LINEAR, moderngl.NEAREST_MIPMAP_NEAREST,
        moderngl.LINEAR_MIPMAP_NEAREST, moderngl.NEAREST_MIPMAP_LINEAR) else 0)
    texels = sum(max(width >> level, 1) * max(height >> level, 1) for level in range(levels))
    return int(texels * texture.components * itemsize * faces)


def _encoded(texels: npt.NDArray[np.float32], srgb: bool) -> npt.NDArray[np.float64]:
    """Linear texels back to the image's encoding (exact inverse of the decode on 8 bits)."""
    values = texels.astype(np.float64)
    if srgb:
        rgb = values[..., :3]
        values[..., :3] = np.where(rgb <= 0.0031308, rgb * 12.92,
                                   1.055 * np.power(np.maximum(rgb, 0.0), 1 / 2.4) - 0.055)
    return values


class GpuTextures:
    """The registry's ``textures``, ``environment_cubes`` and ``blank_texture`` caches."""

    def __init__(self, ctx: moderngl.Context, caches: Registry, limit: int = 16,
                 cube_limit: int = 4) -> None:
        self.ctx = ctx
        self.images: Cache[Texture, moderngl.Texture] = caches.add(Cache(
            "textures", _release, policy="lru", limit=limit,
            nbytes=lambda _, gpu: texture_bytes(gpu), memory="textures",
            minimum=1 + len(MAP_UNITS),
            why_minimum="one draw binds its texture and its emission, specular and "
                        "opacity maps"))
        self.cubes: Cache[Environment, moderngl.TextureCube] = caches.add(Cache(
            "environment_cubes", _release_cube, policy="fifo", limit=cube_limit,
            nbytes=lambda _, cube: texture_bytes(cube, faces=6), memory="textures"))
        self.blanks: Cache[str, moderngl.Texture] = caches.add(Cache(
            "blank_texture", _release, policy="keep",
            nbytes=lambda _, gpu: texture_bytes(gpu), memory="textures"))

    def image(self, texture: Texture) -> moderngl.Texture:
        """The GPU texture of ``texture`` (created once per texture value)."""
        return self.images.use_or_add(texture, lambda: self._create(texture))

    def _create(self, texture: Texture) -> moderngl.Texture:
        texels = texture_texels(texture)
        height, width = texels.shape[:2]
        if texture.image is not None or texture.data is not None:  # a file's or embedded
            data = np.round(np.clip(_encoded(texels, texture.srgb), 0, 1) * 255).astype(np.uint8)
            gpu = self.ctx.texture((width, height), 4, data.tobytes(),
                                   internal_format=GL_SRGB8_ALPHA8 if texture.srgb else None)
        else:
            gpu = self.ctx.texture((width, height), 4, texels.tobytes(), dtype="f4")
        if texture.filter == "trilinear":
            gpu.build_mipmaps()
            gpu.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
        elif texture.filter == "bilinear":
            gpu.filter = (moderngl.LINEAR, moderngl.LINEAR)
        else:
            gpu.filter = (moderngl.NEAREST, moderngl.NEAREST)
        gpu.repeat_x = gpu.repeat_y = texture.wrap == "repeat"  # mirror: folded in GLSL
        return gpu

    def environment(self, environment: Environment) -> moderngl.TextureCube:
        """The cube map of an environment (created once per environment value; turning
        the map turns the lookup only, so one cube serves every orientation)."""
        environment = environment.unoriented()
        return self.cubes.use_or_add(environment, lambda: self._cube(environment))

    def _cube(self, environment: Environment) -> moderngl.TextureCube:
        faces = environment_faces(environment)
        size = faces.shape[1]
        cube = self.ctx.texture_cube((size, size), 4, faces.tobytes(), dtype="f4")
        cube.filter = ((moderngl.NEAREST, moderngl.NEAREST) if environment.filter == "nearest"
                       else (moderngl.LINEAR, moderngl.LINEAR))
        return cube

    def blank(self) -> moderngl.Texture:
        """A 1 x 1 transparent black texture."""
        return self.blanks.use_or_add(_BLANK, lambda: self.ctx.texture((1, 1), 4, bytes(4)))
