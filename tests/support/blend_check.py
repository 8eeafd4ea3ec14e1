"""A drawn image with blended objects against the twin, as tests/features/test_transparency
holds the GL target: every object's silhouettes and depth edges (each drawn alone and
opaque, since a blended surface's edges lie over whatever is behind it) are edges; every
other pixel within ``levels`` / 255 of the twin drawn in the same order with the same
blend, on all four channels."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from pyshade.compare import compare_edge_tolerant, edge_pixels, write_failure_images
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.scene import Scene

from ..conftest import ARTIFACTS

# The GL target's bound on the edge pixels of a blended scene (test_transparency).
MAX_BLENDED_EDGE_FRACTION = 0.01


def blended_edges(scene: Scene, subpixel_bits: int) -> np.ndarray:
    """Silhouettes, depth edges and (flat shading) face edges of every object alone,
    opaque, none of its faces culled."""
    edges = np.zeros(scene.camera.size[::-1], bool)
    for obj in scene.objects:
        alone = replace(scene, objects=(replace(obj, material=replace(
            obj.material, alpha_mode="opaque")),))
        frame = render_reference(alone, cull_hidden_back_faces=False,
                                 subpixel_bits=subpixel_bits)
        edges |= edge_pixels(frame.object_id, frame.depth, near=scene.camera.near,
                             far=scene.camera.far, primitive_id=np.where(
                                 obj.shading == "flat", frame.primitive_id, -1))
    return edges


def check_blended_image(drawn: np.ndarray, scene: Scene, name: str, *, subpixel_bits: int,
                        fixed_point: bool, levels: int) -> int:
    """``drawn`` (H, W, 4 uint8, row 0 at the top) against the twin (``fixed_point``: the
    target stores 8 bits after every blended layer); returns the largest interior error
    in 1/255."""
    reference = render_reference(scene, fixed_point=fixed_point, subpixel_bits=subpixel_bits)
    expected = to_unorm8(reference.color, scene.output_encoding)
    edges = blended_edges(scene, subpixel_bits)
    result = compare_edge_tolerant(drawn, expected, edges, np.ones(edges.shape, bool))
    error = np.abs(drawn[..., :4].astype(int) - expected[..., :4]).max(axis=-1)
    worst = int(error[~edges].max())
    if worst > levels or result.edge_mismatch_fraction > MAX_BLENDED_EDGE_FRACTION:
        write_failure_images(ARTIFACTS, name, drawn, expected, result.comparison)
    assert worst <= levels, (worst, result.summary())
    assert result.edge_mismatch_fraction <= MAX_BLENDED_EDGE_FRACTION, result.summary()
    return worst
