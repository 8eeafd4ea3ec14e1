"""GPU image vs the whole-image reference (reference rasteriser + lighting twin)."""

from __future__ import annotations

import numpy as np

from pyshade.compare import (
    compare_edge_tolerant,
    dilate,
    edge_pixels,
    neighbourhood_mismatches,
    write_failure_images,
)
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import Scene

from ..conftest import ARTIFACTS

# Stated bound: mismatches on silhouette and depth-edge pixels, as a share of the
# covered pixels (measured: at most 0.02 % on the scenes in scenes/).
MAX_EDGE_FRACTION = 0.005
# Lines: pixels with no match within one pixel, as a share of line pixels (measured: 0.2 %).
MAX_UNMATCHED_LINE_FRACTION = 0.01


def check_against_reference(renderer: Renderer, scene: Scene, name: str) -> None:
    frame = renderer.render(scene, surface_outputs=True)
    assert frame.object_id is not None
    wire_ids = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "wireframe"]
    check_image_against_reference(frame.color, np.isin(frame.object_id, wire_ids), scene,
                                  f"{name}-{renderer.backend}")


def check_image_against_reference(gpu: np.ndarray, gpu_lines: np.ndarray, scene: Scene,
                                  name: str, subpixel_bits: int = 8) -> None:
    """``gpu`` (H, W, 4 uint8, row 0 at the top) against the twin, ``gpu_lines`` the
    pixels it drew as wireframe lines: interior pixels within 1/255, edges and lines
    within the bounds above; the twin snaps vertices to ``subpixel_bits`` as the
    rasteriser that drew ``gpu`` does."""
    reference = render_reference(scene, subpixel_bits=subpixel_bits)
    expected = to_unorm8(reference.color, scene.output_encoding)
    wire_ids = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "wireframe"]
    # Lines may sit a pixel apart (DDA vs the diamond-exit rule): they are matched with a
    # one-pixel position tolerance and kept out of the per-pixel comparison.
    ref_lines = np.isin(reference.object_id, wire_ids)
    line_zone = dilate(ref_lines | gpu_lines)
    # Flat shading's face boundaries are colour edges too: a pixel centre on a shared
    # edge may go to either face under fixed-point rounding.
    flat_ids = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "flat"]
    faces = np.where(np.isin(reference.object_id, flat_ids), reference.primitive_id, -1)
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far, primitive_id=faces)
    if reference.reflection is not None:
        # A mirror's pixels show the reflection pass: its silhouettes are edges there too.
        mirror = reference.object_id == scene.mirror_index() + 1  # type: ignore[operator]
        edges |= mirror & edge_pixels(reference.reflection.object_id,
                                      reference.reflection.depth, near=scene.camera.near,
                                      far=scene.camera.far)
    covered = (reference.object_id > 0) & ~line_zone
    result = compare_edge_tolerant(gpu, expected, edges & ~line_zone, covered, mask=~line_zone)
    unmatched = neighbourhood_mismatches(gpu, expected) & line_zone
    lines = max(int(ref_lines.sum()), 1)
    ok = result.ok(MAX_EDGE_FRACTION) and unmatched.sum() <= MAX_UNMATCHED_LINE_FRACTION * lines
    if not ok:
        write_failure_images(ARTIFACTS, name, gpu, expected,
                             result.comparison)
    assert result.interior_mismatches == 0, result.summary()
    assert result.edge_mismatch_fraction <= MAX_EDGE_FRACTION, result.summary()
    assert unmatched.sum() <= MAX_UNMATCHED_LINE_FRACTION * lines, (
        f"{int(unmatched.sum())} of {lines} line pixels have no match within one pixel")
