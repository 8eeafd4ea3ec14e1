"""A NumPy reference rasteriser that follows OpenGL's rules.

- Vertices go to clip space in float64 and triangles are clipped against the near and
  far planes (Sutherland-Hodgman in homogeneous coordinates); with w > 0 afterwards, the
  side planes need no clipping: pixels outside the viewport are simply not visited.
- Window coordinates: x_w = (x_ndc + 1) W / 2, y_w = (y_ndc + 1) H / 2 (y up, as GL),
  z_w = (z_ndc + 1) / 2. Vertex positions are snapped to 1/256 pixel, the sub-pixel
  precision of Mesa's rasterisers, so coverage decisions match theirs.
- A pixel is covered when its centre (x + 0.5, y + 0.5) is inside the triangle; centres
  exactly on an edge belong to the triangle only for its left edges and its edges at the
  smallest window y. That is D3D's top-left rule applied to GL's window coordinates as
  Mesa does (their "top", y = 0, is the image's bottom row); each shared edge is drawn
  exactly once.
- Attributes are interpolated perspective-correctly (barycentrics divided by w, then
  renormalised); depth is interpolated linearly in window space, as GL specifies.
- Depth test LESS in draw order: per pixel the smallest depth wins, ties to the earlier
  fragment.

Vectorised: the candidate pixels of many triangles (their bounding boxes) are expanded
into flat arrays, tested at once, and resolved with one sort.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

SUBPIXEL_STEPS = 256  # 8 subpixel bits, as Mesa's llvmpipe (SwiftShader has 4: 16 steps)
_CHUNK_FRAGMENTS = 4_000_000


@dataclass(frozen=True)
class ClippedTriangles:
    """Triangles after near/far clipping, each tied back to its source triangle.

    ``weights[k]`` (3 x 3) gives, for each of triangle k's corners, its barycentric
    weights over the source triangle ``source[k]``'s three vertices.
    """

    clip: Array      # (K, 3, 4) clip-space corners
    source: IntArray  # (K,) index of the source triangle
    weights: Array   # (K, 3, 3)


def clip_near_far(clip: Array) -> ClippedTriangles:
    """Clip (T, 3, 4) clip-space triangles against -w <= z <= w."""
    z, w = clip[..., 2], clip[..., 3]
    inside = (z >= -w) & (z <= w)
    whole = inside.all(axis=1)
    # near: z + w >= 0; far: w - z >= 0
    return _clipped(clip, whole, ~whole & (inside.any(axis=1) | _straddles(clip)),
                    lambda index: [partial(_slab_distance, clip[index], sign)
                                   for sign in (1.0, -1.0)])


def _clipped(clip: Array, whole: npt.ArrayLike, crossing: npt.ArrayLike,
             planes: Callable[[int], list[Callable[[Array], float]]]) -> ClippedTriangles:
    """The ``whole`` triangles as they are and the ``crossing`` ones clipped by the distance
    functions ``planes(index)`` gives (Sutherland-Hodgman on corners held as barycentric
    weights), each remaining polygon fanned back into triangles."""
    whole, crossing = np.asarray(whole, bool), np.asarray(crossing, bool)
    identity = np.broadcast_to(np.eye(3), (clip.shape[0], 3, 3))
    kept_clip = [clip[whole]]
    kept_source = [np.flatnonzero(whole)]
    kept_weights = [identity[whole]]
    for index in np.flatnonzero(crossing):
        polygon = [np.eye(3)[i] for i in range(3)]  # corners as weights
        for distance in planes(int(index)):
            polygon = _clip_polygon(polygon, distance)
            if len(polygon) < 3:
                break
        for k in range(1, len(polygon) - 1):
            corners = np.array([polygon[0], polygon[k], polygon[k + 1]])
            kept_clip.append((corners @ clip[index])[None])
            kept_source.append(np.array([index]))
            kept_weights.append(corners[None])
    return ClippedTriangles(np.concatenate(kept_clip), np.concatenate(kept_source),
                            np.concatenate(kept_weights))


def _straddles(clip: Array) -> npt.NDArray[np.bool_]:
    # A triangle with every corner outside can still cross the slab (one corner in
    # front of the near plane, one behind the far plane).
    z, w = clip[..., 2], clip[..., 3]
    return np.logical_and((z < -w).any(axis=1), (z > w).any(axis=1))


def clip_by_distances(clip: Array, distances: Array) -> ClippedTriangles:
    """Clip (T, 3, 4) clip-space triangles where the per-corner ``distances`` (T, 3), linear
    over each triangle, turn negative: GL's user clip plane (gl_ClipDistance[0] >= 0)."""
    inside = distances >= 0
    whole = inside.all(axis=1)
    return _clipped(clip, whole, ~whole & inside.any(axis=1),
                    lambda index: [partial(_corner_distance, distances[index])])


def then(first: ClippedTriangles, second: ClippedTriangles) -> ClippedTriangles:
    """``second`` (a clipping of first.clip) tied back to first's source triangles."""
    return ClippedTriangles(second.clip, first.source[second.source],
                            np.einsum("kij,kjl->kil", second.weights,
                                      first.weights[second.source]))


def _slab_distance(corners: Array, sign: float, weights: Array) -> float:
    point = weights @ corners  # near: w + z >= 0 (sign 1); far: w - z >= 0 (sign -1)
    return float(point[3] + sign * point[2])


def _corner_distance(distances: Array, weights: Array) -> float:
    return float(weights @ distances)  # clip distances are linear over the triangle


def _clip_polygon(polygon: list[Array], distance: Callable[[Array], float]) -> list[Array]:
    """Sutherland-Hodgman against one plane: ``distance`` of a corner (as weights) >= 0."""
    out: list[Array] = []
    for i, current in enumerate(polygon):
        following = polygon[(i + 1) % len(polygon)]
        d0, d1 = distance(current), distance(following)
        if d0 >= 0:
            out.append(current)
        if (d0 >= 0) != (d1 >= 0):
            t = d0 / (d0 - d1)
            out.append(current + t * (following - current))
    return out


def to_window(clip: Array, size: tuple[int, int],
              subpixel_steps: int = SUBPIXEL_STEPS) -> Array:
    """Clip (..., 4) -> window (..., 4) = (x_w, y_w, z_w, 1/w), x and y snapped to
    1 / ``subpixel_steps`` of a pixel, as the rasteriser being matched snaps them."""
    width, height = size
    w = clip[..., 3]
    ndc = clip[..., :3] / w[..., None]
    x = (ndc[..., 0] + 1.0) * 0.5 * width
    y = (ndc[..., 1] + 1.0) * 0.5 * height
    x = np.round(x * subpixel_steps) / subpixel_steps
    y = np.round(y * subpixel_steps) / subpixel_steps
    return np.stack([x, y, (ndc[..., 2] + 1.0) * 0.5, 1.0 / w], axis=-1)


@dataclass(frozen=True)
class Coverage:
    """The winning fragment of every pixel (GL's y-up rows: row 0 at the bottom)."""

    triangle: IntArray          # (H, W) index into the rasterised triangles, -1 = none
    barycentric: Array          # (H, W, 3) perspective-correct weights of the corners
    depth: Array                # (H, W) window depth, 1.0 where nothing was drawn
    front_facing: npt.NDArray[np.bool_]  # (H, W) counter-clockwise in window space


def _empty_buffers(size: tuple[int, int], depth_buffer: Array | None
                   ) -> tuple[Array, IntArray, Array, npt.NDArray[np.bool_]]:
    """Flat per-pixel buffers before any fragment: the depth (1.0, or what earlier draws
    left), the winning triangle (-1), its barycentric weights and whether it faced front."""
    width, height = size
    depth: Array = np.full(height * width, 1.0) if depth_buffer is None else \
        depth_buffer.reshape(-1).astype(np.float64).copy()
    return (depth, np.full(height * width, -1, np.int64), np.zeros((height * width, 3)),
            np.zeros(height * width, bool))


def _coverage(size: tuple[int, int], depth: Array, triangle: IntArray, bary: Array,
              front: npt.NDArray[np.bool_]) -> Coverage:
    width, height = size
    return Coverage(triangle.reshape(height, width), bary.reshape(height, width, 3),
                    depth.reshape(height, width), front.reshape(height, width))


def rasterize(window: Array, size: tuple[int, int], *, depth_offset: Array | None = None,
              depth_buffer: Array | None = None) -> Coverage:
    """Rasterise (K, 3, 4) window-space triangles in order with the depth test LESS.

    ``depth_buffer`` (H, W), when given, is the depth already in the buffer (earlier
    draws); ``depth_offset`` (K,) is added to each triangle's fragment depths.
    """
    best_depth, best_triangle, best_bary, best_front = _empty_buffers(size, depth_buffer)

    area, x0, y0, x1, counts = _bounding_boxes(window, size)
    for start, stop in _chunks(counts):
        _rasterize_chunk(window, area, x0, y0, x1, counts, start, stop, size,
                         depth_offset, best_depth, best_triangle, best_bary, best_front)
    return _coverage(size, best_depth, best_triangle, best_bary, best_front)


def _top_left(ax: Array, ay: Array, bx: Array, by: Array) -> npt.NDArray[np.bool_]:
    # Mesa's rule: D3D's top-left rule on GL window coordinates, "top" being the smallest
    # y. For counter-clockwise corners (y up) a left edge runs downward (dy < 0) and the
    # horizontal edge at the smallest y runs toward +x.
    dy = by - ay
    dx = bx - ax
    owned: npt.NDArray[np.bool_] = (dy < 0) | ((dy == 0) & (dx > 0))
    return owned


@dataclass(frozen=True)
class Fragments:
    """Every fragment of a draw that passes the depth test against the buffer, in drawing
    order (by triangle; within a triangle by pixel). Pixels are GL rows: y * W + x."""

    pixel: IntArray        # (F,)
    triangle: IntArray     # (F,) index into the rasterised triangles
    barycentric: Array     # (F, 3) perspective-correct weights of the corners
    depth: Array           # (F,) window depth
    front_facing: npt.NDArray[np.bool_]  # (F,)


def _bounding_boxes(window: Array, size: tuple[int, int]
                    ) -> tuple[Array, IntArray, IntArray, IntArray, IntArray]:
    width, height = size
    x, y = window[..., 0], window[..., 1]
    area = (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])
    x0 = np.clip(np.floor(x.min(axis=1) - 0.5).astype(np.int64), 0, width)
    x1 = np.clip(np.ceil(x.max(axis=1) - 0.5).astype(np.int64) + 1, 0, width)
    y0 = np.clip(np.floor(y.min(axis=1) - 0.5).astype(np.int64), 0, height)
    y1 = np.clip(np.ceil(y.max(axis=1) - 0.5).astype(np.int64) + 1, 0, height)
    counts = np.where(area != 0, np.maximum(x1 - x0, 0) * np.maximum(y1 - y0, 0), 0)
    return area, x0, y0, x1, counts


def _chunks(counts: IntArray) -> list[tuple[int, int]]:
    """Consecutive triangle ranges of at most _CHUNK_FRAGMENTS candidate pixels each."""
    ranges = []
    start = 0
    total = counts.size
    while start < total:
        stop = start + 1
        budget = counts[start]
        while stop < total and budget + counts[stop] <= _CHUNK_FRAGMENTS:
            budget += counts[stop]
            stop += 1
        ranges.append((start, stop))
        start = stop
    return ranges


def rasterize_fragments(window: Array, size: tuple[int, int], *,
                        depth_buffer: Array | None = None) -> Fragments:
    """Every fragment of (K, 3, 4) window-space triangles passing the depth test LESS
    against ``depth_buffer`` (H, W) without writing it: what a draw with depth writes off
    (blending) or with fragments still to be discarded (an alpha test) receives."""
    width, height = size
    buffer = np.ones(height * width) if depth_buffer is None else \
        depth_buffer.reshape(-1).astype(np.float64)
    area, x0, y0, x1, counts = _bounding_boxes(window, size)
    parts = []
    for start, stop in _chunks(counts):
        found = _chunk_fragments(window, area, x0, y0, x1, counts, start, stop, size, None)
        if found is not None:
            pixel, depth, triangle, perspective, front = found
            passed = depth < buffer[pixel]
            parts.append((pixel[passed], triangle[passed], perspective[passed], depth[passed],
                          front[passed]))
    if not parts:
        return Fragments(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros((0, 3)),
                         np.zeros(0), np.zeros(0, bool))
    pixel, triangle, perspective, depth, front = (np.concatenate(column)
                                                  for column in zip(*parts, strict=True))
    order = np.lexsort((pixel, triangle))
    return Fragments(pixel[order], triangle[order], perspective[order], depth[order],
                     front[order])


def _chunk_fragments(window: Array, area: Array, x0: IntArray, y0: IntArray, x1: IntArray,
                     counts: IntArray, start: int, stop: int, size: tuple[int, int],
                     depth_offset: Array | None
                     ) -> tuple[IntArray, Array, IntArray, Array, npt.NDArray[np.bool_]] | None:
    """The covered pixels of triangles start..stop with depth in [0, 1]: (pixel, depth,
    triangle, perspective-correct weights, front facing), or None."""
    width, _ = size
    chunk_counts = counts[start:stop]
    if chunk_counts.sum() == 0:
        return None
    triangle = np.repeat(np.arange(start, stop), chunk_counts)
    offsets = np.repeat(np.cumsum(chunk_counts) - chunk_counts, chunk_counts)
    local = np.arange(triangle.size) - offsets
    span = (x1 - x0)[triangle]
    px = x0[triangle] + local % span
    py = y0[triangle] + local // span
    cx = px + 0.5
    cy = py + 0.5

    corners = window[triangle]
    ccw = area[triangle] > 0
    # Orient every triangle counter-clockwise for the edge tests (GL draws both faces).
    order = np.where(ccw[:, None], [0, 1, 2], [0, 2, 1])
    corners = np.take_along_axis(corners, order[:, :, None], axis=1)
    vx, vy = corners[..., 0], corners[..., 1]
    edges = []
    inside = np.ones(triangle.size, bool)
    for a, b in ((1, 2), (2, 0), (0, 1)):  # edge opposite corner 0, 1, 2
        e = (vx[:, b] - vx[:, a]) * (cy - vy[:, a]) - (vy[:, b] - vy[:, a]) * (cx - vx[:, a])
        owned = _top_left(vx[:, a], vy[:, a], vx[:, b], vy[:, b])
        inside &= (e > 0) | ((e == 0) & owned)
        edges.append(e)
    if not inside.any():
        return None
    keep = np.flatnonzero(inside)
    lam = np.stack([e[keep] for e in edges], axis=1)
    lam /= lam.sum(axis=1, keepdims=True)
    corners = corners[keep]
    triangle = triangle[keep]
    depth = (lam * corners[..., 2]).sum(axis=1)
    if depth_offset is not None:
        depth = depth + depth_offset[triangle]
    perspective = lam * corners[..., 3]
    perspective /= perspective.sum(axis=1, keepdims=True)
    # Undo the re-ordering so weights refer to the triangle's own corner order.
    back = np.argsort(order[keep], axis=1)
    perspective = np.take_along_axis(perspective, back, axis=1)
    pixel = py[keep] * width + px[keep]
    # GL clips depth to [0, 1].
    valid = (depth >= 0.0) & (depth <= 1.0)
    return (pixel[valid], depth[valid], triangle[valid], perspective[valid],
            ccw[keep][valid])


def _rasterize_chunk(window: Array, area: Array, x0: IntArray, y0: IntArray, x1: IntArray,
                     counts: IntArray, start: int, stop: int, size: tuple[int, int],
                     depth_offset: Array | None, best_depth: Array, best_triangle: IntArray,
                     best_bary: Array, best_front: npt.NDArray[np.bool_]) -> None:
    found = _chunk_fragments(window, area, x0, y0, x1, counts, start, stop, size,
                             depth_offset)
    if found is None:
        return
    pixel, depth, triangle, perspective, front = found
    # Smallest depth per pixel, ties to the earlier triangle; then against the buffer.
    sort = np.lexsort((triangle, depth, pixel))
    pixel, depth = pixel[sort], depth[sort]
    first = np.ones(pixel.size, bool)
    first[1:] = pixel[1:] != pixel[:-1]
    chosen = sort[first]
    pixel, depth = pixel[first], depth[first]
    wins = depth < best_depth[pixel]
    chosen, pixel = chosen[wins], pixel[wins]
    best_depth[pixel] = depth[wins]
    best_triangle[pixel] = triangle[chosen]
    best_bary[pixel] = perspective[chosen]
    best_front[pixel] = front[chosen]


def nearest(fragments: Fragments, size: tuple[int, int],
            depth_buffer: Array | None = None) -> Coverage:
    """The winning fragment of every pixel among ``fragments`` (those an alpha test kept):
    the smallest depth, ties to the earlier triangle, as :func:`rasterize` decides."""
    best_depth, best_triangle, best_bary, best_front = _empty_buffers(size, depth_buffer)
    sort = np.lexsort((fragments.triangle, fragments.depth, fragments.pixel))
    pixel = fragments.pixel[sort]
    first = np.ones(pixel.size, bool)
    first[1:] = pixel[1:] != pixel[:-1]
    chosen = sort[first]
    pixel = pixel[first]
    wins = fragments.depth[chosen] < best_depth[pixel]
    chosen, pixel = chosen[wins], pixel[wins]
    best_depth[pixel] = fragments.depth[chosen]
    best_triangle[pixel] = fragments.triangle[chosen]
    best_bary[pixel] = fragments.barycentric[chosen]
    best_front[pixel] = fragments.front_facing[chosen]
    return _coverage(size, best_depth, best_triangle, best_bary, best_front)
