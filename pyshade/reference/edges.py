"""Wireframes in the twin: a depth-only fill pushed back by polygon offset, then the
triangles' edges as one-pixel lines tested with depth <= against it."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .raster import Coverage, rasterize

Array = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
# GL polygon offset (1, 1) on a 24-bit depth buffer: factor * max slope + units * 2^-24.
POLYGON_OFFSET = (1.0, 1.0)
DEPTH_RESOLUTION = 2.0 ** -24


def depth_slopes(window: Array) -> Array:
    """max(|dz/dx|, |dz/dy|) per window-space triangle (GL's polygon-offset slope)."""
    x, y, z = window[..., 0], window[..., 1], window[..., 2]
    e1x, e1y, e1z = x[:, 1] - x[:, 0], y[:, 1] - y[:, 0], z[:, 1] - z[:, 0]
    e2x, e2y, e2z = x[:, 2] - x[:, 0], y[:, 2] - y[:, 0], z[:, 2] - z[:, 0]
    area = e1x * e2y - e2x * e1y
    with np.errstate(divide="ignore", invalid="ignore"):
        dzdx = (e1z * e2y - e2z * e1y) / area
        dzdy = (e2z * e1x - e1z * e2x) / area
    slopes: Array = np.nan_to_num(np.maximum(np.abs(dzdx), np.abs(dzdy)), posinf=0.0)
    return slopes


def fill_depth(window: Array, size: tuple[int, int], depth: Array) -> Array:
    """``depth`` with the triangles' depths, pushed back by POLYGON_OFFSET, written in."""
    factor, units = POLYGON_OFFSET
    offset = factor * depth_slopes(window) + units * DEPTH_RESOLUTION
    fill = rasterize(window, size, depth_offset=offset, depth_buffer=depth)
    updated = depth.copy()
    drawn = fill.triangle >= 0
    updated[drawn] = np.clip(fill.depth[drawn], 0.0, 1.0)
    return updated


def rasterize_edges(window: Array, size: tuple[int, int], depth: Array) -> Coverage:
    """One-pixel lines along every triangle edge, depth test <= against ``depth``.

    For an x-major edge, each pixel column whose centre lies in [x_start, x_end) gets
    the pixel the line crosses at that centre (y-major likewise): the usual digital
    differential analyser, close to GL's diamond-exit rule but not identical to it; a
    comparison of wireframes therefore allows lines to sit one pixel off.
    """
    width, height = size
    best_depth = np.full(height * width, np.inf)
    best_triangle = np.full(height * width, -1, np.int64)
    best_bary = np.zeros((height * width, 3))
    for a, b in ((0, 1), (1, 2), (2, 0)):
        pixel, triangle, z, inv_w = _edge_pixels(window, a, b, size)
        visible = z <= depth.reshape(-1)[pixel]
        order = np.lexsort((triangle[visible], z[visible], pixel[visible]))
        pixel_v = pixel[visible][order]
        first = np.ones(pixel_v.size, bool)
        first[1:] = pixel_v[1:] != pixel_v[:-1]
        chosen = np.flatnonzero(visible)[order][first]
        pixel_c = pixel[chosen]
        better = z[chosen] < best_depth[pixel_c]
        chosen, pixel_c = chosen[better], pixel_c[better]
        best_depth[pixel_c] = z[chosen]
        best_triangle[pixel_c] = triangle[chosen]
        weights = np.zeros((chosen.size, 3))
        weights[:, a] = inv_w[chosen, 0]
        weights[:, b] = inv_w[chosen, 1]
        best_bary[pixel_c] = weights
    drawn = best_triangle >= 0
    best_depth[~drawn] = 1.0
    return Coverage(best_triangle.reshape(height, width), best_bary.reshape(height, width, 3),
                    best_depth.reshape(height, width), np.ones((height, width), bool))


def _edge_pixels(window: Array, a: int, b: int, size: tuple[int, int]
                 ) -> tuple[IntArray, IntArray, Array, Array]:
    """The pixels (y W + x) of every triangle's edge from corner ``a`` to ``b``, with the
    triangle, the window depth there and the perspective-correct weights of a and b."""
    width, height = size
    start, end = window[:, a], window[:, b]
    dx = end[:, 0] - start[:, 0]
    dy = end[:, 1] - start[:, 1]
    x_major = np.abs(dx) >= np.abs(dy)
    length = np.where(x_major, np.abs(dx), np.abs(dy))
    major_start = np.where(x_major, start[:, 0], start[:, 1])
    major_end = np.where(x_major, end[:, 0], end[:, 1])
    low = np.ceil(np.minimum(major_start, major_end) - 0.5).astype(np.int64)
    high = np.ceil(np.maximum(major_start, major_end) - 0.5).astype(np.int64)
    counts = np.maximum(high - low, 0)
    triangle = np.repeat(np.arange(len(window)), counts)
    offsets = np.repeat(np.cumsum(counts) - counts, counts)
    centre = low[triangle] + (np.arange(triangle.size) - offsets) + 0.5
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (centre - major_start[triangle]) / (major_end - major_start)[triangle]
    t = np.clip(np.nan_to_num(t), 0.0, 1.0)
    s, e = start[triangle], end[triangle]
    minor = np.where(x_major[triangle], s[:, 1] + t * (e[:, 1] - s[:, 1]),
                     s[:, 0] + t * (e[:, 0] - s[:, 0]))
    px = np.where(x_major[triangle], np.floor(centre), np.floor(minor)).astype(np.int64)
    py = np.where(x_major[triangle], np.floor(minor), np.floor(centre)).astype(np.int64)
    keep = (px >= 0) & (px < width) & (py >= 0) & (py < height) & (length[triangle] > 0)
    px, py, t, triangle = px[keep], py[keep], t[keep], triangle[keep]
    s, e = start[triangle], end[triangle]
    z = s[:, 2] + t * (e[:, 2] - s[:, 2])
    # Perspective-correct position along the edge: weights over corners a and b.
    inv_w = np.stack([(1 - t) * s[:, 3], t * e[:, 3]], axis=1)
    inv_w /= inv_w.sum(axis=1, keepdims=True)
    return py * width + px, triangle, z, inv_w
