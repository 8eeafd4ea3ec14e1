"""The NumPy twin of texturing: ``shaders/texture/sample_texture.glsl`` and
``textured.glsl``, with OpenGL's texel addressing.

- nearest: texel (floor(s W), floor(t H)) of level 0;
- bilinear: the four texels around (s W - 0.5, t H - 0.5), weighted by the fractions;
- wrap: repeat takes indices modulo the size, clamp clips them to the edge; mirrored
  repeat folds the coordinate (as the GLSL does) and clamps;
- trilinear: levels made by 2 x 2 box filtering (as glGenerateMipmap), the level of detail
  lambda = log2(max(|d(s W, t H)/dx|, |d(s W, t H)/dy|)) from the texture coordinates'
  screen derivatives, bilinear on levels floor(lambda) and floor(lambda) + 1, blended.
  GPUs take the derivatives per 2 x 2 pixel quad and approximate the lengths, so the twin's
  level can differ by a fraction; that is the stated tolerance of trilinear comparisons.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import numpy.typing as npt

from ..scene import Material, Texture
from ..scene.texels import texture_texels

Array = npt.NDArray[np.float64]


def fold(st: Array, mirror: bool) -> Array:
    """Mirrored repeat's fold of the coordinate into [0, 1]: 1 - |mod(st, 2) - 1|."""
    return 1.0 - np.abs(np.mod(st, 2.0) - 1.0) if mirror else st


def _wrap(index: npt.NDArray[np.int64], size: int, repeat: bool) -> npt.NDArray[np.int64]:
    return np.mod(index, size) if repeat else np.clip(index, 0, size - 1)


def _bilinear(texels: Array, st: Array, repeat: bool) -> Array:
    height, width = texels.shape[:2]
    x = st[:, 0] * width - 0.5
    y = st[:, 1] * height - 0.5
    x0, y0 = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    a, b = (x - x0)[:, None], (y - y0)[:, None]
    x1, y1 = _wrap(x0 + 1, width, repeat), _wrap(y0 + 1, height, repeat)
    x0, y0 = _wrap(x0, width, repeat), _wrap(y0, height, repeat)
    result: Array = ((1 - a) * (1 - b) * texels[y0, x0] + a * (1 - b) * texels[y0, x1]
                     + (1 - a) * b * texels[y1, x0] + a * b * texels[y1, x1])
    return result


def _nearest(texels: Array, st: Array, repeat: bool) -> Array:
    height, width = texels.shape[:2]
    x = _wrap(np.floor(st[:, 0] * width).astype(np.int64), width, repeat)
    y = _wrap(np.floor(st[:, 1] * height).astype(np.int64), height, repeat)
    result: Array = texels[y, x]
    return result


@lru_cache(maxsize=8)
def _levels(texture: Texture) -> tuple[Array, ...]:
    levels = [texture_texels(texture).astype(np.float64)]
    while max(levels[-1].shape[:2]) > 1:
        top = levels[-1]
        h, w = max(top.shape[0] // 2, 1), max(top.shape[1] // 2, 1)
        cropped = top[:h * 2 if top.shape[0] > 1 else 1, :w * 2 if top.shape[1] > 1 else 1]
        rows = 2 if top.shape[0] > 1 else 1
        cols = 2 if top.shape[1] > 1 else 1
        levels.append(cropped.reshape(h, rows, w, cols, 4).mean(axis=(1, 3)))
    return tuple(levels)


def sample_texture(texture: Texture, uv: npt.ArrayLike, lod: npt.ArrayLike | None = None
                   ) -> Array:
    """RGBA (N, 4) of ``texture`` at texture coordinates uv (N, 2), as GL samples it.

    ``lod`` (N,), the level of detail lambda, is needed for trilinear filtering only.
    """
    st = fold(np.asarray(uv, np.float64) * np.asarray(texture.scale), texture.wrap == "mirror")
    repeat = texture.wrap == "repeat"
    texels = texture_texels(texture).astype(np.float64)
    if texture.filter == "nearest":
        return _nearest(texels, st, repeat)
    if texture.filter == "bilinear" or lod is None:
        return _bilinear(texels, st, repeat)
    levels = _levels(texture)
    lam = np.clip(np.asarray(lod, np.float64), 0.0, len(levels) - 1)
    low = np.floor(lam).astype(np.int64)
    out = np.zeros((len(st), 4))
    for level in np.unique(low):
        rows = low == level
        below = _bilinear(levels[level], st[rows], repeat)
        above = _bilinear(levels[min(level + 1, len(levels) - 1)], st[rows], repeat)
        frac = (lam[rows] - level)[:, None]
        out[rows] = (1 - frac) * below + frac * above
    return out


def level_of_detail(texture: Texture, uv_image: npt.ArrayLike,
                    covered: npt.ArrayLike) -> Array:
    """Per-pixel lambda from an (H, W, 2) image of texture coordinates.

    Screen derivatives are differences to the next pixel, right and down, or to the
    previous one where the next is not covered (a GPU's helper pixels extrapolate the
    coordinates there; differences into the background would not).
    """
    texels = texture_texels(texture)
    size = np.array([texels.shape[1], texels.shape[0]], np.float64)
    # The mirror fold flips the derivatives' signs, not their lengths: unfolded
    # coordinates give the same lambda.
    st = np.asarray(uv_image, np.float64) * np.asarray(texture.scale) * size
    inside = np.asarray(covered, bool)

    def derivative(axis: int) -> Array:
        step = np.diff(st, axis=axis)                       # next - this
        valid = np.logical_and(np.delete(inside, -1, axis), np.delete(inside, 0, axis))
        pad = [(0, 0)] * 3
        pad[axis] = (0, 1)
        forward = np.pad(step, pad)
        forward_ok = np.pad(valid, pad[:2])
        pad[axis] = (1, 0)
        backward = np.pad(step, pad)
        backward_ok = np.pad(valid, pad[:2])
        chosen: Array = np.where(forward_ok[..., None], forward,
                                 np.where(backward_ok[..., None], backward, 0.0))
        return chosen

    rho = np.maximum(np.linalg.norm(derivative(1), axis=-1),
                     np.linalg.norm(derivative(0), axis=-1))
    with np.errstate(divide="ignore"):
        lam: Array = np.where(inside & (rho > 0), np.log2(rho), 0.0)
    return lam


def modulated_part(material: Material) -> Material:
    """The material's terms the texture modulates: rho_a, rho_d (and rho_s when the
    texture modulates specular); no emission."""
    from dataclasses import replace

    modulate = material.texture is not None and material.texture.modulate_specular
    return replace(material, specular=material.specular if modulate else (0.0, 0.0, 0.0),
                   emission=(0.0, 0.0, 0.0), ambient=material.rho_a)


def unmodulated_part(material: Material) -> Material:
    """The terms it leaves alone: rho_s (unless modulated); no emission."""
    from dataclasses import replace

    modulate = material.texture is not None and material.texture.modulate_specular
    return replace(material, ambient=(0.0, 0.0, 0.0), diffuse=(0.0, 0.0, 0.0),
                   specular=(0.0, 0.0, 0.0) if modulate else material.specular,
                   emission=(0.0, 0.0, 0.0))


def textured_material(material: Material, texel: npt.ArrayLike) -> Material:
    """Per-pixel material for Phong shading: rho_a and rho_d (and rho_s) times the texel,
    as arrays (N, 3) the lighting twin broadcasts over."""
    from dataclasses import replace

    texel = np.asarray(texel, np.float64)[..., :3]
    modulate = material.texture is not None and material.texture.modulate_specular
    specular = np.asarray(material.specular) * texel if modulate else material.specular
    return replace(material, ambient=np.asarray(material.rho_a) * texel,  # type: ignore[arg-type]
                   diffuse=np.asarray(material.diffuse) * texel,  # type: ignore[arg-type]
                   specular=specular)  # type: ignore[arg-type]


def _map(texture: Texture | None, uv: npt.ArrayLike, lod: npt.ArrayLike | None,
         channels: slice) -> Array:
    n = len(np.asarray(uv))
    if texture is None:
        return np.ones((n, channels.stop - (channels.start or 0)))
    return sample_texture(texture, uv, lod)[:, channels]


def emission_map(material: Material, uv: npt.ArrayLike, lod: npt.ArrayLike | None = None
                 ) -> Array:
    """The emission texel (N, 3) at uv: emission x texel; 1 without an emission map."""
    return _map(material.emission_texture, uv, lod, slice(0, 3))


def specular_map(material: Material, uv: npt.ArrayLike, lod: npt.ArrayLike | None = None
                 ) -> Array:
    """The specular texel (N, 3) at uv: rho_s x texel; 1 without a specular map."""
    return _map(material.specular_texture, uv, lod, slice(0, 3))


def opacity_map(material: Material, uv: npt.ArrayLike, lod: npt.ArrayLike | None = None
                ) -> Array:
    """The opacity texel's first channel (N,) at uv; 1 without an opacity map."""
    return _map(material.opacity_texture, uv, lod, slice(0, 1))[:, 0]
