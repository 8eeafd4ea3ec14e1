"""Textures and environment maps as the model names them: where their texels come from
(an image file, embedded bytes, a checker, a procedural sky) and how they are sampled.
Decoding the texels is :mod:`pyshade.scene.texels`' work; nothing here reads a file."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
import numpy.typing as npt

from ...errors import SceneError
from .rules import (
    Boolean,
    Choice,
    Colors,
    IntPair,
    OrNone,
    Paths,
    PowerOfTwo,
    Text,
    Vector,
    check_fields,
    ruled,
)
from .types import (
    ENVIRONMENT_FILTERS,
    TEXTURE_FILTERS,
    TEXTURE_WRAPS,
    TextureFilter,
    TextureWrap,
    Vec3,
)


def matrix3(m: npt.NDArray[np.float64]) -> tuple[Vec3, Vec3, Vec3]:
    """A 3 x 3 array as hashable rows."""
    rows = [(float(r[0]), float(r[1]), float(r[2])) for r in m]
    return (rows[0], rows[1], rows[2])


@dataclass(frozen=True)
class Texture:
    """An image (PNG, JPEG, ... read with Pillow) or a procedural checker that modulates
    rho_d and rho_a (and rho_s with ``modulate_specular``) by the sampled colour.

    ``srgb``: the image's colours are sRGB-encoded (PNG/JPEG photographs and paintings)
    and are decoded to linear before filtering; False for data textures. A checker's
    colours are linear. ``scale`` multiplies the texture coordinates (tiling).
    """

    image: str | None = ruled(None, OrNone(Text()))
    checker: tuple[int, int] | None = ruled(None, OrNone(IntPair(1, 4096)))  # squares along u, v
    checker_colors: tuple[Vec3, Vec3] = ruled(((1.0, 1.0, 1.0), (0.2, 0.2, 0.2)),
                                              Colors(2, "two colours"))
    filter: TextureFilter = ruled("bilinear", Choice(TEXTURE_FILTERS))
    wrap: TextureWrap = ruled("repeat", Choice(TEXTURE_WRAPS))
    srgb: bool = ruled(True, Boolean())
    scale: tuple[float, float] = ruled((1.0, 1.0), Vector(2))
    modulate_specular: bool = ruled(False, Boolean())
    # The encoded image file itself (PNG, JPEG, ...), for images that live inside another
    # file (a .glb's buffer views, a data URI); ``image`` then only names it in reports.
    data: bytes | None = field(default=None, repr=False)


def check_texture(texture: Texture, source: str, prefix: str) -> None:
    """A texture's fields, and one source of texels: an image (a file or its bytes) or a
    checker."""
    check_fields(texture, source, prefix)
    has_image = texture.image is not None or texture.data is not None
    if has_image == (texture.checker is not None):
        raise SceneError(source, prefix, "needs either image = \"file\" or checker = [u, v]")


IDENTITY: tuple[Vec3, Vec3, Vec3] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


@dataclass(frozen=True)
class Environment:
    """What reflective surfaces reflect: a cube map from six square images (+x, -x, +y,
    -y, +z, -z, rows top down as GL's cube-map convention has them), one equirectangular
    image, or a procedural sky (zenith, horizon and ground colours, linear)."""

    faces: tuple[str, ...] | None = ruled(
        None, OrNone(Paths(6, "six images: +x, -x, +y, -y, +z, -z")))
    equirect: str | None = ruled(None, OrNone(Text()))
    sky: tuple[Vec3, Vec3, Vec3] = ruled(
        ((0.25, 0.45, 0.85), (0.9, 0.9, 0.95), (0.3, 0.25, 0.2)),
        Colors(3, "three colours: zenith, horizon, ground"))
    size: int = ruled(128, PowerOfTwo())  # face size for the sky and equirect resampling
    filter: Literal["nearest", "bilinear"] = ruled("bilinear", Choice(ENVIRONMENT_FILTERS))
    srgb: bool = ruled(True, Boolean())
    # World to map directions: a reflected ray r is looked up at orientation @ r (rows).
    # TOML's rotate = [x, y, z] turns the map by those angles; a mirror's pass reflects it.
    orientation: tuple[Vec3, Vec3, Vec3] = IDENTITY

    def __post_init__(self) -> None:
        m = np.asarray(self.orientation, np.float64)
        if m.shape != (3, 3) or not np.isfinite(m).all() \
                or not np.allclose(m @ m.T, np.eye(3), atol=1e-6):
            raise ValueError("an environment's orientation must be a 3 x 3 rotation (or "
                             f"reflection) matrix, got {m.tolist()!r}")
        object.__setattr__(self, "orientation", matrix3(m))  # hashable rows

    def unoriented(self) -> Environment:
        """The same map, unturned: what its cube-map texels depend on."""
        return replace(self, orientation=IDENTITY)


def check_environment(environment: Environment, source: str, prefix: str) -> None:
    """An environment's fields, and at most one image source (faces or equirect)."""
    check_fields(environment, source, prefix)
    if environment.faces and environment.equirect:
        raise SceneError(source, prefix, "give faces or equirect, not both")


