"""Whole images from the NumPy twin: the reference rasteriser plus the lighting twin.

``render_reference(scene)`` draws a scene the way the GPU renderer does, in float64:
objects in order, depth test LESS, and per shading model

- ``phong``: the equation per pixel at the perspective-correct interpolated position and
  normal;
- ``gouraud``: the equation per vertex, colours interpolated perspective-correctly;
- ``flat``: the equation once per face at its centre with the true face normal (in
  compatibility mode GL_FLAT instead: the provoking vertex's lit colour);
- ``wireframe``: a depth-only fill pushed back by polygon offset, then the triangles'
  edges as one-pixel lines (depth test <=), in the edge colour or lit per fragment.

Vertex colours multiply rho_a and rho_d (per fragment for Phong, per vertex for Gouraud,
the face's mean RGBA for flat shading), texels after them; alpha = opacity x texel alpha x
opacity texel x vertex alpha. Objects are drawn in pyshade.plan.draw_order's order: masked
ones discard fragments below the cut-off before the depth test resolves, blended ones
(triangles sorted far to near) combine every fragment in front of the opaque depth with
C = a C_src + (1 - a) C_dst, A = a + (1 - a) A_dst, without writing depth. With several
blended fragments on one pixel, a trilinear texture's level of detail is taken from the
coordinates of the last one drawn there.

A planar mirror is drawn as the GPU draws it: first the scene reflected in its plane
(``Scene.mirrored``), triangles clipped at the plane as GL clips by gl_ClipDistance, then
the mirror's fragments mix in that image's pixel under them (``planar_reflection``).

The twin draws the same frame plan as the GPU (pyshade.plan.plan_frame): the mirror's
pass, then the main pass, each object in the plan's order with the features the plan
gives it (pyshade.reference.surface shades them, pyshade.reference.edges draws lines).
The plan's shadow passes have no twin here: visibility comes in as images (``visibility``),
exact shadows are pyshade.reference.shadows'.

It returns the colour and the buffers a comparison needs to find silhouettes and depth
edges (object id, primitive id, window depth), row 0 at the top like the GPU's images.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ..plan import Draw, FramePlan, plan_frame
from ..plan.draw_order import back_to_front
from ..scene import Camera, Scene
from ..scene.meshes import check_texture_coordinates
from . import lighting as ref
from .edges import DEPTH_RESOLUTION, POLYGON_OFFSET, fill_depth, rasterize_edges
from .raster import (
    SUBPIXEL_STEPS,
    ClippedTriangles,
    Coverage,
    Fragments,
    clip_by_distances,
    clip_near_far,
    nearest,
    rasterize,
    rasterize_fragments,
    then,
    to_window,
)
from .surface import Surface, World, interpolate, world_of

Array = npt.NDArray[np.float64]
__all__ = ["DEPTH_RESOLUTION", "POLYGON_OFFSET", "ReferenceFrame", "render_reference"]


@dataclass(frozen=True)
class ReferenceFrame:
    """The twin's image (H, W, 4) float64 and its per-pixel buffers, row 0 at the top."""

    color: Array
    depth: Array                       # window depth, 1.0 for the background
    object_id: npt.NDArray[np.int32]   # 0 background, i + 1 for scene.objects[i]
    primitive_id: npt.NDArray[np.int32]  # source triangle, -1 for the background
    position: Array                    # (H, W, 3) world position, 0 for the background
    normal: Array                      # (H, W, 3) unit normal as modelled, 0 background
    view_depth: Array                  # distance along the viewing axis, 0 background
    reflection: ReferenceFrame | None = None  # what a planar mirror shows (its pass)
    # (H, W, 3) the albedo output's twin (Surface.albedo), 0 for the background; None
    # only where a frame is made without one
    albedo: Array | None = None


@dataclass
class _Buffers:
    """A pass's buffers in GL rows (row 0 at the bottom), as drawn."""

    color: Array
    depth: Array
    object_id: npt.NDArray[np.int32]
    primitive_id: npt.NDArray[np.int32]
    position: Array
    normal: Array
    albedo: Array

    @classmethod
    def cleared(cls, size: tuple[int, int], background: tuple[float, ...]) -> _Buffers:
        width, height = size
        color = np.empty((height, width, 4))
        color[...] = background
        return cls(color, np.ones((height, width)), np.zeros((height, width), np.int32),
                   np.full((height, width), -1, np.int32), np.zeros((height, width, 3)),
                   np.zeros((height, width, 3)), np.zeros((height, width, 3)))

    def frame(self, camera: Camera, reflection: ReferenceFrame | None) -> ReferenceFrame:
        covered = self.object_id > 0
        view_depth = np.where(covered, (self.position - camera.eye) @ camera.forward(), 0.0)

        def top_down(a: npt.NDArray[np.generic]) -> npt.NDArray[np.generic]:
            return np.flipud(a).copy()

        return ReferenceFrame(top_down(self.color), top_down(self.depth),  # type: ignore[arg-type]
                              top_down(self.object_id), top_down(self.primitive_id),  # type: ignore[arg-type]
                              top_down(self.position), top_down(self.normal),  # type: ignore[arg-type]
                              top_down(view_depth), reflection,  # type: ignore[arg-type]
                              albedo=top_down(self.albedo))  # type: ignore[arg-type]


def render_reference(scene: Scene, size: tuple[int, int] | None = None,
                     clip_plane: npt.ArrayLike | None = None, *,
                     cull_hidden_back_faces: bool = True,
                     visibility: dict[int, npt.ArrayLike] | None = None,
                     reflection_visibility: dict[int, npt.ArrayLike] | None = None,
                     fixed_point: bool = False, plan: FramePlan | None = None,
                     subpixel_bits: int = 8) -> ReferenceFrame:
    """Render ``scene``'s frame plan with the reference rasteriser and the lighting twin
    (float64).

    ``clip_plane`` (4,): keep only where dot(plane, (x, y, z, 1)) >= 0 (a mirror's pass).
    Back faces are culled where the GPU renderer culls them (pyshade.plan.culling), unless
    ``cull_hidden_back_faces`` is False. ``visibility``: per directed-light index, an
    (H, W) image (row 0 at the top) of the share of that light reaching each pixel, such
    as a frame's own shadow-map ``visibility``; ``reflection_visibility`` the same for
    the mirror's pass (its pixels: ``ReferenceFrame.reflection``). The twin has no shadow
    maps of its own (exact shadows are pyshade.reference.shadows'). ``plan``: the frame
    plan to draw, such as the GPU's own (``Renderer.frame_plan``; default: plan_frame of
    the prepared scene). ``subpixel_bits``: the precision window coordinates are snapped
    to before rasterising, 8 as Mesa's llvmpipe, 4 as SwiftShader (WebGL2 in headless
    Chromium, pyshade.web)."""
    size = size or scene.camera.size
    steps = 2 ** subpixel_bits
    scene = scene.prepared() if plan is None else plan.scene
    check_texture_coordinates(scene)
    if plan is None:
        plan = plan_frame(scene, cull_hidden_back_faces=cull_hidden_back_faces
                          and clip_plane is None)
    reflection = None
    if plan.mirror is not None:
        mirror = plan.mirror
        reflection = _draw_pass(mirror.scene, mirror.draws, size, mirror.plane,
                                reflection_visibility, None, False, steps=steps)
    reflected = None if reflection is None else \
        np.flipud(reflection.color).reshape(-1, 4)  # GL rows, as drawn
    return _draw_pass(scene, plan.main.draws, size, clip_plane, visibility, reflected,
                      fixed_point, reflection, steps=steps)


def _draw_pass(scene: Scene, draws: tuple[Draw, ...], size: tuple[int, int],
               clip_plane: npt.ArrayLike | None, visibility: dict[int, npt.ArrayLike] | None,
               reflected: Array | None, fixed_point: bool,
               reflection: ReferenceFrame | None = None, *,
               steps: int = SUBPIXEL_STEPS) -> ReferenceFrame:
    """One surface pass: its draws in order (opaque and masked objects in scene order,
    then blended ones far to near), depth test LESS."""
    buffers = _Buffers.cleared(size, scene.background)
    camera = scene.camera
    view_projection = camera.projection_matrix(size) @ camera.view_matrix()
    # GL rows, as drawn
    seen = {j: np.flipud(np.asarray(image, np.float64)).reshape(-1)
            for j, image in (visibility or {}).items()}
    plane = None if clip_plane is None else np.asarray(clip_plane, float)
    for draw in draws:
        world = world_of(draw.obj, draw.features)
        if draw.blended:
            world = replace(world, faces=world.faces[back_to_front(world.positions,
                                                                   world.faces, scene)])
        clipped, window = _projected(world, view_projection, size, plane, steps)
        if draw.cull_back_faces:
            clipped, window = _front_faces(clipped, window, world.winding_sign)
        surface = Surface(scene, draw.obj, draw.features, world, clipped, size, seen,
                          reflected)
        if draw.blended:
            _blend(buffers.color, surface, rasterize_fragments(window, size,
                                                               depth_buffer=buffers.depth),
                   fixed_point)
            continue
        _write(buffers, draw, surface, _coverage(buffers, draw, surface, window, size))
    return buffers.frame(camera, reflection)


def _projected(world: World, view_projection: Array, size: tuple[int, int],
               plane: Array | None, steps: int = SUBPIXEL_STEPS
               ) -> tuple[ClippedTriangles, Array]:
    """The triangles in clip space, clipped at the near and far planes (and ``plane``),
    and their window coordinates."""
    homogeneous = np.hstack([world.positions, np.ones((len(world.positions), 1))])
    clip = (homogeneous @ view_projection.T)[world.faces]  # (T, 3, 4)
    if plane is None:
        clipped = clip_near_far(clip)
    else:
        cut = clip_by_distances(clip, (homogeneous @ plane)[world.faces])
        clipped = then(cut, clip_near_far(cut.clip))
    return clipped, to_window(clipped.clip, size, steps)


def _front_faces(clipped: ClippedTriangles, window: Array, winding_sign: float
                 ) -> tuple[ClippedTriangles, Array]:
    """GL's facing: the sign of the window-space area, flipped by a mirroring model."""
    x, y = window[..., 0], window[..., 1]
    area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    front = area * winding_sign > 0
    return ClippedTriangles(clipped.clip[front], clipped.source[front],
                            clipped.weights[front]), window[front]


def _coverage(buffers: _Buffers, draw: Draw, surface: Surface, window: Array,
              size: tuple[int, int]) -> Coverage:
    """Which triangle each pixel shows: wireframe edges over their pushed-back fill,
    masked fragments past the alpha test, or the nearest triangle."""
    if draw.features.shading == "wireframe":
        buffers.depth = fill_depth(window, size, buffers.depth)
        return rasterize_edges(window, size, buffers.depth)
    if draw.features.alpha_mode == "mask":
        fragments = rasterize_fragments(window, size, depth_buffer=buffers.depth)
        _, alpha = surface.shade(fragments.triangle, fragments.barycentric, fragments.pixel,
                                 fragments.front_facing, colour=False)
        kept = ref.alpha_test(alpha, ref.ALPHA_MASK, draw.obj.material.alpha_cutoff)
        return nearest(Fragments(fragments.pixel[kept], fragments.triangle[kept],
                                 fragments.barycentric[kept], fragments.depth[kept],
                                 fragments.front_facing[kept]), size, buffers.depth)
    return rasterize(window, size, depth_buffer=buffers.depth)


def _write(buffers: _Buffers, draw: Draw, surface: Surface, coverage: Coverage) -> None:
    """The covered pixels' colour, depth, ids, position, normal and albedo."""
    drawn = coverage.triangle >= 0
    if not drawn.any():
        return
    world, clipped, features = surface.world, surface.clipped, draw.features
    triangle = coverage.triangle[drawn]
    source = clipped.source[triangle]
    pixels = np.flatnonzero(drawn.reshape(-1))
    buffers.color[drawn, :3], _ = surface.shade(triangle, coverage.barycentric[drawn], pixels,
                                                coverage.front_facing[drawn])
    weights = np.einsum("ni,nij->nj", coverage.barycentric[drawn], clipped.weights[triangle])
    corners = world.faces[source]  # (n, 3) vertex indices
    buffers.color[drawn, 3] = 1.0
    buffers.depth[drawn] = coverage.depth[drawn]
    buffers.object_id[drawn] = draw.index + 1
    buffers.primitive_id[drawn] = source
    buffers.position[drawn] = interpolate(world.positions, corners, weights)
    if features.shading == "flat" and not features.gl21:  # GL_FLAT: vertex normals
        p = world.positions[world.faces[source]]
        m = ref.face_normal(p[:, 0], p[:, 1], p[:, 2], world.winding_sign)
    else:
        m = interpolate(world.normals, corners, weights)
    buffers.normal[drawn] = ref.safe_normalize(m)
    buffers.albedo[drawn] = surface.albedo(triangle, coverage.barycentric[drawn], pixels)


def _blend(color: Array, surface: Surface, fragments: Fragments,
           fixed_point: bool = False) -> None:
    """Blend every fragment into ``color`` (H, W, 4, GL rows) in drawing order:
    C = a C_src + (1 - a) C_dst, A = a + (1 - a) A_dst (``fixed_point``: sources clamped
    to [0, 1], the buffer stored in 8 bits before and after every blend)."""
    if not fragments.pixel.size:
        return
    rgb, alpha = surface.shade(fragments.triangle, fragments.barycentric, fragments.pixel,
                               fragments.front_facing)
    flat = color.reshape(-1, 4)

    def stored(values: Array) -> Array:
        result: Array = np.round(np.clip(values, 0.0, 1.0) * 255.0) / 255.0 \
            if fixed_point else values
        return result

    if fixed_point:
        rgb, alpha = np.clip(rgb, 0.0, 1.0), np.clip(alpha, 0.0, 1.0)
        flat[:] = stored(flat)
    # Fragments are in drawing order; the k-th one at each pixel is blended in round k.
    order = np.argsort(fragments.pixel, kind="stable")
    pixel = fragments.pixel[order]
    starts = np.flatnonzero(np.r_[True, pixel[1:] != pixel[:-1]])
    rank = np.arange(pixel.size) - np.repeat(starts, np.diff(np.r_[starts, pixel.size]))
    for k in range(int(rank.max()) + 1):
        chosen = order[rank == k]
        a = alpha[chosen][:, None]
        where = fragments.pixel[chosen]
        flat[where, :3] = stored(a * rgb[chosen] + (1.0 - a) * flat[where, :3])
        flat[where, 3] = stored(a[:, 0] + (1.0 - a[:, 0]) * flat[where, 3])
