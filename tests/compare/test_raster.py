"""The reference rasteriser's own rules: fill rule, clipping, interpolation, depth."""

from __future__ import annotations

import moderngl
import numpy as np
import pytest

from pyshade.reference.raster import clip_near_far, rasterize, to_window
from pyshade.render import Renderer

SIZE = (32, 32)


def _clip(xy: np.ndarray, z: float | np.ndarray = 0.0, w: float = 1.0) -> np.ndarray:
    """(T, 3, 2) NDC corners -> (T, 3, 4) clip coordinates."""
    out = np.zeros((*xy.shape[:2], 4))
    out[..., :2] = xy * w
    out[..., 2] = np.asarray(z) * w
    out[..., 3] = w
    return out


def _grid_triangles(rng: np.random.Generator, cells: int = 6, jitter: bool = True) -> np.ndarray:
    """A triangulated grid (every pixel covered once), diagonals and windings at random."""
    g = np.stack(np.meshgrid(np.linspace(-1, 1, cells + 1), np.linspace(-1, 1, cells + 1)), -1)
    if jitter:  # half-pixel steps: many pixel centres land exactly on edges
        g = g + rng.integers(-2, 3, size=g.shape) * (1.0 / SIZE[0])
        g[0, :, 1], g[-1, :, 1], g[:, 0, 0], g[:, -1, 0] = -1, 1, -1, 1
    triangles = []
    for i in range(cells):
        for j in range(cells):
            a, b, c, d = g[i, j], g[i, j + 1], g[i + 1, j], g[i + 1, j + 1]
            triangles += [[a, b, d], [a, d, c]] if rng.random() < 0.5 else [[a, b, c], [b, d, c]]
    tris = np.array(triangles)
    flip = rng.random(len(tris)) < 0.4
    tris[flip] = tris[flip][:, ::-1]
    return tris


@pytest.mark.parametrize("seed", range(8))
def test_shared_edges_are_drawn_exactly_once(seed: int) -> None:
    rng = np.random.default_rng(seed)
    window = to_window(_clip(_grid_triangles(rng)), SIZE)
    hits = np.zeros(SIZE[::-1], int)
    for triangle in window:
        hits += rasterize(triangle[None], SIZE).triangle >= 0
    np.testing.assert_array_equal(hits, 1)


def test_pixel_centres_on_edges_follow_the_top_left_rule() -> None:
    # A 4x4 pixel square from (0, 0) to (4, 4) in window space split along the diagonal
    # through pixel centres (0.5, 0.5), (1.5, 1.5), ...: each centre belongs to one half.
    ndc = np.array([[[-1, -1], [0, -1], [0, 0]], [[-1, -1], [0, 0], [-1, 0]]], float) * 1.0
    window = to_window(_clip(ndc), (8, 8))
    coverage = rasterize(window, (8, 8))
    diagonal = [coverage.triangle[i, i] for i in range(4)]
    assert len(set(diagonal)) == 1 and diagonal[0] >= 0
    assert (coverage.triangle[:4, :4] >= 0).all() and (coverage.triangle[4:, :] < 0).all()
    # A square whose four edges run through pixel centres: window x, y in [0.5, 2.5].
    # Left edges and the edges at the smallest window y own their centres (Mesa's rule:
    # D3D's top-left rule on GL's window coordinates, whose "top" is the image's bottom).
    lo, hi = -0.75, 0.25  # window 0.5 and 2.5 in a 4x4 viewport
    square = np.array([[[lo, lo], [hi, lo], [hi, hi]], [[lo, lo], [hi, hi], [lo, hi]]])
    covered = rasterize(to_window(_clip(square), (4, 4)), (4, 4)).triangle >= 0
    expected = np.zeros((4, 4), bool)
    expected[0:2, 0:2] = True  # rows (window y) 0, 1; columns (window x) 0, 1
    np.testing.assert_array_equal(covered, expected)


def test_perspective_correct_interpolation_matches_the_ray_plane_intersection() -> None:
    # A floor plane y = -1 seen by a camera at the origin looking down -z (fov 90 degrees).
    near, far = 0.1, 100.0
    f = 1.0
    projection = np.array([[f, 0, 0, 0], [0, f, 0, 0],
                           [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
                           [0, 0, -1, 0]])
    corners = np.array([[-5, -1, -1], [5, -1, -1], [5, -1, -50], [-5, -1, -50]], float)
    homogeneous = np.hstack([corners, np.ones((4, 1))]) @ projection.T
    triangles = homogeneous[np.array([[0, 1, 2], [0, 2, 3]])]
    clipped = clip_near_far(triangles)
    coverage = rasterize(to_window(clipped.clip, SIZE), SIZE)
    drawn = coverage.triangle >= 0
    rows, _ = np.nonzero(drawn)
    weights = np.einsum("ni,nij->nj", coverage.barycentric[drawn],
                        clipped.weights[coverage.triangle[drawn]])
    source = clipped.source[coverage.triangle[drawn]]
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    interpolated_z = np.einsum("nj,nj->n", weights, corners[faces[source], 2])
    # Analytic: the ray through the pixel centre hits y = -1 at z = -1 / ndc_y (f = 1).
    ndc_y = (rows + 0.5) / SIZE[1] * 2 - 1
    expected_z = 1.0 / ndc_y
    np.testing.assert_allclose(interpolated_z, expected_z, rtol=2e-3)  # vertices snap 1/256 px


def test_clipping_keeps_only_the_part_inside_near_and_far() -> None:
    # One triangle from in front of the near plane to behind the far plane.
    triangle = np.array([[[-0.5, -0.5, -2.0, 1.0], [0.5, -0.5, 2.0, 1.0], [0.0, 0.5, 0.0, 1.0]]])
    clipped = clip_near_far(triangle)
    assert len(clipped.clip) >= 2
    z, w = clipped.clip[..., 2], clipped.clip[..., 3]
    assert (z >= -w - 1e-12).all() and (z <= w + 1e-12).all()
    # Each clipped corner is a convex combination of the source corners.
    assert np.allclose(clipped.weights.sum(axis=2), 1.0) and (clipped.weights >= -1e-12).all()
    np.testing.assert_allclose(np.einsum("kij,jl->kil", clipped.weights, triangle[0]),
                               clipped.clip)
    everything_behind = triangle.copy()
    everything_behind[..., 2] = 5.0
    assert len(clip_near_far(everything_behind).clip) == 0


def test_depth_less_keeps_the_nearest_and_ties_go_to_the_first() -> None:
    square = np.array([[[-1, -1], [1, -1], [1, 1]], [[-1, -1], [1, 1], [-1, 1]]], float)
    near_square = _clip(square, z=-0.5)
    far_square = _clip(square, z=0.5)
    both = np.concatenate([far_square, near_square, near_square])
    coverage = rasterize(to_window(both, SIZE), SIZE)
    assert set(np.unique(coverage.triangle)) == {2, 3}  # the first of the two near squares
    np.testing.assert_allclose(coverage.depth, 0.25)


def test_gpu_coverage_matches_the_reference(renderer: Renderer) -> None:
    """llvmpipe and the reference agree on which triangle owns each pixel."""
    rng = np.random.default_rng(7)
    with renderer.current():
        ctx = renderer.ctx
        program = ctx.program(
            vertex_shader="#version 330 core\nin vec4 in_position; in float in_id;\n"
                          "flat out float v_id;\nvoid main() { gl_Position = in_position; "
                          "v_id = in_id; }\n",
            fragment_shader="#version 330 core\nflat in float v_id; out vec4 color;\n"
                            "void main() { color = vec4(v_id / 255.0, 0.0, 0.0, 1.0); }\n")
        framebuffer = ctx.simple_framebuffer(SIZE)
        mismatched = total = 0
        try:
            for _ in range(30):
                tris = _grid_triangles(rng)
                clip = _clip(tris)
                ids = np.repeat(np.arange(1, len(clip) + 1, dtype="f4"), 3)
                data = np.hstack([clip.reshape(-1, 4).astype("f4"), ids[:, None]])
                vbo = ctx.buffer(data.tobytes())
                vao = ctx.vertex_array(program, [(vbo, "4f 1f", "in_position", "in_id")])
                framebuffer.use()
                framebuffer.clear(0.0, 0.0, 0.0, 0.0)
                ctx.disable(moderngl.DEPTH_TEST)
                vao.render(moderngl.TRIANGLES)
                raw = np.frombuffer(framebuffer.read(components=4), np.uint8)
                gpu = raw.reshape(SIZE[1], SIZE[0], 4)[..., 0].astype(int) - 1
                vao.release()
                vbo.release()
                reference = rasterize(to_window(clip, SIZE), SIZE).triangle
                mismatched += int((gpu != reference).sum())
                total += gpu.size
        finally:
            framebuffer.release()
            program.release()
    # Measured: 0 of 30720 on llvmpipe; a rare centre exactly on an edge next to the
    # viewport border can round the other way.
    assert mismatched <= total * 1e-4, f"{mismatched} of {total} pixels owned differently"
