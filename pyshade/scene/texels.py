"""Texel decoding: what the GPU path uploads and the twin samples, from what the scene
model names (image files, embedded encoded bytes, checkers, procedural skies).

- images: Pillow reads them as RGBA, / 255; sRGB-encoded ones are decoded to linear
  (IEC 61966-2-1) before filtering, as GL decodes sRGB textures; row 0 is the image's
  bottom (GL's t = 0);
- checkers: 16 texels per square, in the texture's two linear colours;
- environments: six cube faces (+x, -x, +y, -y, +z, -z, row = t * N), from six images,
  one equirectangular image resampled at each face texel's direction, or a sky.

Unreadable images raise :class:`~pyshade.errors.SceneError` naming the file.
"""

from __future__ import annotations

import io
from functools import lru_cache
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ..errors import SceneError
from .model import Environment, Texture, Vec3

Array = npt.NDArray[np.float64]


def srgb_to_linear(c: Array) -> Array:
    """The sRGB decoding function (IEC 61966-2-1), as GL applies it to sRGB textures:
    c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4."""
    linear: Array = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return linear


def texture_texels(texture: Texture) -> npt.NDArray[np.float32]:
    """The texture as linear RGBA float32, (H, W, 4), row 0 at the bottom (t = 0)."""
    if texture.data is not None:
        return _texels_from_bytes(texture.data, texture.image or "<embedded image>",
                                  texture.srgb)
    if texture.checker is not None:
        return _checker(texture.checker, texture.checker_colors)
    assert texture.image is not None
    return _texels_from_file(texture.image, _mtime(texture.image), texture.srgb)


def _mtime(path: str) -> float:
    return Path(path).stat().st_mtime if Path(path).exists() else 0.0


@lru_cache(maxsize=16)
def _checker(squares: tuple[int, int], colors: tuple[Vec3, Vec3]) -> npt.NDArray[np.float32]:
    squares_u, squares_v = squares
    size = 16  # texels per square
    ii, jj = np.meshgrid(np.arange(squares_v * size), np.arange(squares_u * size),
                         indexing="ij")
    odd = ((ii // size) + (jj // size)) % 2 == 1
    rgb = np.where(odd[..., None], np.asarray(colors[1]), np.asarray(colors[0]))
    out = np.concatenate([rgb, np.ones((*odd.shape, 1))], axis=-1)
    return out.astype(np.float32)


def _decoded(opened: str | io.BytesIO, name: str, srgb: bool, mode: str = "RGBA") -> Array:
    """An image's channels / 255 (sRGB decoded to linear), rows top down as stored."""
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(opened) as picture:
            array = np.asarray(picture.convert(mode), dtype=np.float64) / 255.0
    except (OSError, UnidentifiedImageError) as exc:
        raise SceneError(name, "<image>", f"cannot be read as an image ({exc})") from None
    if srgb:
        array[..., :3] = srgb_to_linear(array[..., :3])
    return array


@lru_cache(maxsize=16)
def _texels_from_file(image: str, mtime: float, srgb: bool) -> npt.NDArray[np.float32]:
    array = _decoded(image, image, srgb)
    return np.flipud(array).astype(np.float32).copy()  # GL's t = 0 is the bottom row


@lru_cache(maxsize=16)
def _texels_from_bytes(data: bytes, name: str, srgb: bool) -> npt.NDArray[np.float32]:
    array = _decoded(io.BytesIO(data), name, srgb)
    return np.flipud(array).astype(np.float32).copy()


def face_directions(size: int) -> Array:
    """(6, N, N, 3) unit directions through every texel centre of every face."""
    centre = (np.arange(size) + 0.5) / size * 2 - 1
    tc, sc = np.meshgrid(centre, centre, indexing="ij")  # row = t, column = s
    one = np.ones_like(sc)
    faces = [np.stack(d, -1) for d in (
        (one, -tc, -sc), (-one, -tc, sc), (sc, one, tc),
        (sc, -one, -tc), (sc, -tc, one), (-sc, -tc, -one))]
    directions = np.stack(faces)
    unit: Array = directions / np.linalg.norm(directions, axis=-1, keepdims=True)
    return unit


def sky_colour(directions: Array, zenith: npt.ArrayLike, horizon: npt.ArrayLike,
               ground: npt.ArrayLike) -> Array:
    """A procedural sky: horizon to zenith by sqrt(height), quickly to ground below."""
    y = directions[..., 1:2]
    up = np.asarray(horizon) + (np.asarray(zenith) - np.asarray(horizon)) * np.sqrt(
        np.clip(y, 0, 1))
    down = np.asarray(horizon) + (np.asarray(ground) - np.asarray(horizon)) * np.clip(
        -y * 5, 0, 1)
    result: Array = np.where(y >= 0, up, down)
    return result


def environment_faces(environment: Environment) -> npt.NDArray[np.float32]:
    """(6, N, N, 4) linear RGBA faces of an environment, face order +x, -x, +y, -y, +z,
    -z; row = t * N."""
    if environment.faces:
        images = [_decoded(f, f, environment.srgb, "RGB") for f in environment.faces]
        shapes = {im.shape[:2] for im in images}
        if len(shapes) != 1 or images[0].shape[0] != images[0].shape[1]:
            sizes = ", ".join(f"{im.shape[1]}x{im.shape[0]}" for im in images)
            raise SceneError(str(environment.faces[0]), "faces", f"cube faces must be square "
                             f"and of one size, got {sizes}")
        rgb = np.stack(images)
    else:
        directions = face_directions(environment.size)
        if environment.equirect:
            picture = _decoded(environment.equirect, environment.equirect, environment.srgb,
                               "RGB")
            h, w = picture.shape[:2]
            u = (np.arctan2(directions[..., 0], -directions[..., 2]) / (2 * np.pi) + 0.5) * w
            v = np.arccos(np.clip(directions[..., 1], -1, 1)) / np.pi * h
            rgb = picture[np.clip(v.astype(int), 0, h - 1), np.mod(u.astype(int), w)]
        else:
            rgb = sky_colour(directions, *environment.sky)
    alpha = np.ones((*rgb.shape[:3], 1))
    return np.concatenate([rgb, alpha], axis=-1).astype(np.float32)
