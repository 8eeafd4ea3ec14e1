"""The passes of a frame, as objects: what each draws, in which order, with which variant.

A frame is drawn in four kinds of pass (pyshade.plan.plan builds them, in this order):

- ``shadow``: one per shadow-casting light, the scene's objects into that light's depth
  map (a point light's six cube faces as tiles of one map);
- ``mirror``: the scene reflected in the planar mirror's plane, clipped by it, into the
  image the mirror mixes in;
- ``main``: the scene from the camera into the frame's render target;
- ``readback``: MSAA resolved, colour encoded, the planes and tiles read back from that
  target (pyshade.plan.outputs's output plan).

Each drawing pass holds its draw list: the objects in draw order (opaque and masked in
scene order, then blended ones farthest first, pyshade.plan.draw_order) with the
ShaderFeatures each is drawn with. Nothing here touches GL: the GPU renderer executes a
plan and the NumPy twin rasterises the same one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from ..scene import Light, Scene, SceneObject, Transform
from ..variant.source import ShaderFeatures
from .outputs import OutputPlan, PlanKey

PassKind = Literal["shadow", "mirror", "main", "readback"]
PASS_KINDS: tuple[PassKind, ...] = ("shadow", "mirror", "main", "readback")
Matrix = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Draw:
    """One object of a pass: ``index`` is its place in the pass's scene (object id - 1),
    ``cull_back_faces`` whether its back faces may be culled (pyshade.plan.culling),
    ``uber_program`` the uber program it is drawn with, switched to ``features`` by
    uniforms (None: the specialised program of ``features``)."""

    index: int
    obj: SceneObject
    features: ShaderFeatures
    cull_back_faces: bool = False
    uber_program: ShaderFeatures | None = None

    @property
    def program(self) -> ShaderFeatures:
        """The variant compiled for this draw."""
        return self.uber_program or self.features

    @property
    def blended(self) -> bool:
        return self.features.alpha_mode == "blend"


@dataclass(frozen=True, eq=False)
class ShadowPass:
    """Light ``light_index`` (among the scene's directed lights) into shadow map
    ``index`` (among the shadow-casting ones: its texture unit's place).

    ``views``: (world to clip space, lower-left corner of the tile) per face drawn, each
    face ``face_size`` texels square; ``lookup``: world to the map's light space as the
    main pass reads it (a point light: the offset from the light); ``depth_range``: a
    point light's near and far planes (else unused); ``origin``: the render origin the
    map is drawn from (pyshade.plan.render_origin; its bounds' centre, 0 unless far), on
    which the map's depths do not depend."""

    index: int
    light_index: int
    light: Light
    map_size: tuple[int, int]
    face_size: int
    views: tuple[tuple[Matrix, tuple[int, int]], ...]
    lookup: Matrix
    depth_range: tuple[float, float]
    draws: tuple[Draw, ...]
    kind: PassKind = "shadow"
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def casters(self) -> tuple[tuple[str, Transform], ...]:
        """What the map holds besides the light: every object's mesh and placement."""
        return tuple((draw.obj.mesh.key, draw.obj.transform) for draw in self.draws)


@dataclass(frozen=True, eq=False)
class MirrorPass:
    """The scene reflected in the mirror's plane (``scene``, from Scene.mirrored),
    clipped by ``plane`` (keep dot(plane, (x, 1)) >= 0); ``reflect`` is the reflection
    (its own inverse): a point of the reflected scene is ``reflect`` of a real one, so the
    real scene's shadow maps serve it through ``lookup @ reflect``."""

    scene: Scene
    plane: Matrix
    reflect: Matrix
    mirror_index: int  # the mirror among the main pass's objects
    draws: tuple[Draw, ...]
    kind: PassKind = "mirror"

    def shadow_lookup(self, shadow: ShadowPass) -> Matrix:
        """World of the reflected scene to ``shadow``'s light space."""
        lookup: Matrix = shadow.lookup @ self.reflect
        return lookup


@dataclass(frozen=True, eq=False)
class MainPass:
    """The scene from the camera: with ``surface`` the raw surface planes after colour,
    or with ``outputs`` an output plan's data attachments instead; into the tile of
    ``size`` at ``corner`` (its lower-left pixel; (0, 0) and the whole target but in an
    atlas)."""

    scene: Scene
    draws: tuple[Draw, ...]
    surface: bool = False
    outputs: tuple[str, ...] = ()
    corner: tuple[int, int] = (0, 0)
    size: tuple[int, int] = (0, 0)
    kind: PassKind = "main"


@dataclass(frozen=True)
class ReadbackPass:
    """After the main passes: MSAA resolved (when ``target`` has samples), then
    ``output``'s planes read back from ``target``, colour encoded to 8-bit sRGB on the GPU
    first with ``encode_srgb``; one set of planes per tile, each ``tile_size`` at its
    lower-left corner in ``tiles``. ``encoding``: what the frames' colour holds (8-bit
    colour encoded so; float colour stays linear, labelled with it for its files)."""

    output: OutputPlan
    target: PlanKey
    encode_srgb: bool = False
    tiles: tuple[tuple[int, int], ...] = ((0, 0),)
    tile_size: tuple[int, int] = (0, 0)
    encoding: Literal["linear", "srgb"] = "linear"
    kind: PassKind = "readback"

    @property
    def resolve(self) -> bool:
        """Whether the multisampled target is resolved before reading."""
        return self.target.samples > 0

    def details(self) -> str:
        """What the readback does besides reading, in words ("" for a plain read)."""
        done = [f"{self.target.samples} samples resolved"] if self.resolve else []
        if self.encode_srgb:
            done.append("colour encoded to sRGB on the GPU")
        if len(self.tiles) > 1:
            done.append(f"{len(self.tiles)} tiles of {self.tile_size[0]} x "
                        f"{self.tile_size[1]} cut out")
        return f" ({'; '.join(done)})" if done else ""

    def planes(self) -> tuple[str, ...]:
        """Colour (when read), the planes after it in attachment order, window depth."""
        names = (("color",) if self.output.color else ()) + self.output.attachments
        return names + (("window_depth",) if self.output.window_depth else ())


Pass = ShadowPass | MirrorPass | MainPass | ReadbackPass


def reflection_matrix(plane: npt.ArrayLike) -> Matrix:
    """The 4 x 4 reflection in the plane n.x + d = 0 given as Scene.mirrored's clip plane
    -(n, d): x' = x - 2 (n.x + d) n."""
    p = np.asarray(plane, np.float64)
    n, d = -p[:3], -float(p[3])
    reflect = np.eye(4)
    reflect[:3, :3] -= 2.0 * np.outer(n, n)
    reflect[:3, 3] = -2.0 * d * n
    return reflect
