"""A drawn image with shadow maps against the twin and exact shadows, in the two parts the
GL target is held in (tests/features/test_shadows.py).

The twin has no shadow maps of its own. Lighting: the image against the twin given the
GL target's own visibility (a frame's surface outputs), away from geometric edges, from a
pixel's reach of the exact shadow's boundary and from where that visibility is
fractional (PCF taps that disagree). Shadowing: the image's own visibility against exact
(ray-cast) shadows, |visibility - exact| > 0.5 counting as shadowed differently. The
image's visibility is read from its colour, which is linear in it: C = C(0) + v (C(1) -
C(0)), C(v) the twin lit with visibility v, on the channel the light adds most to.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from pyshade.compare import dilate, edge_pixels
from pyshade.reference import lighting as ref
from pyshade.reference.image import ReferenceFrame, render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.reference.shadows import exact_visibility, shadowing_disagreement
from pyshade.scene import Scene

# Where the light adds less than this below saturation, the colour says too little of
# the visibility to read it.
READABLE_SPAN = 8 / 255


@dataclass(frozen=True)
class ShadowAgreement:
    """``lit_differently``: pixels off by more than 1/255 where the GL target's lookup is
    unambiguous (off edges and shadow boundaries), ``max_error`` the largest difference
    there (1/255); ``disagreeing`` and ``share``: pixels the light reaches shadowed
    differently from exact shadows, and their share of the reached pixels read;
    ``read_share``: the share of the reached pixels whose visibility could be read."""

    lit_differently: int
    max_error: int
    reached: int
    disagreeing: int
    share: float
    read_share: float


def shadow_agreement(drawn: npt.NDArray[np.uint8], scene: Scene,
                     gl_visibility: npt.NDArray[np.floating],
                     subpixel_bits: int) -> ShadowAgreement:
    """``drawn`` (H, W, 4, row 0 at the top; linear output) of ``scene``, whose shadow-
    casting lights all see ``gl_visibility`` (one light, or identical ones)."""
    lights = scene.prepared().directed_lights()
    casting = [j for j, light in enumerate(lights) if light.casts_shadows]
    image = drawn.astype(int)

    def twin(visibility: npt.NDArray[np.floating]) -> ReferenceFrame:
        return render_reference(scene, subpixel_bits=subpixel_bits,
                                visibility={j: visibility for j in casting})

    reference = twin(gl_visibility)
    expected = to_unorm8(reference.color, scene.output_encoding).astype(int)
    flat = [i + 1 for i, o in enumerate(scene.objects) if o.shading == "flat"]
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far, primitive_id=np.where(
                            np.isin(reference.object_id, flat), reference.primitive_id, -1))
    covered = reference.object_id > 0
    P, m = reference.position[covered], reference.normal[covered]
    light = lights[casting[0]]
    exact = np.ones(covered.shape, np.int32)
    exact[covered] = exact_visibility(scene, P, light)
    boundary = dilate(edge_pixels(exact, np.zeros(covered.shape), near=1.0, far=2.0))
    whole = ((gl_visibility == 0.0) | (gl_visibility == 1.0)) & ~edges & ~boundary
    error = np.abs(image - expected)[..., :3].max(axis=-1)
    s = (np.broadcast_to(np.asarray(light.direction, float), P.shape)
         if light.type == "directional" else np.asarray(light.position) - P)
    reached = np.zeros(covered.shape, bool)
    reached[covered] = (ref.lambert(s, m) > 0) & (ref.spot_factor(light, s) > 0)
    dark = twin(np.zeros(covered.shape)).color[..., :3]
    lit = twin(np.ones(covered.shape)).color[..., :3]
    channel = np.argmax(lit - dark, axis=-1)[..., None]

    def pick(values: npt.NDArray[np.floating]) -> npt.NDArray[np.float64]:
        picked: npt.NDArray[np.float64] = np.take_along_axis(values, channel, -1)[..., 0]
        return picked

    span = pick(lit - dark)
    readable = covered & ~edges & (span >= READABLE_SPAN) & (pick(lit) <= 1.0)
    visibility = (pick(image[..., :3] / 255.0) - pick(dark)) / np.where(readable, span, 1.0)
    count, share = shadowing_disagreement(visibility[readable], exact[readable],
                                          reached[readable])
    return ShadowAgreement(int((whole & (error > 1)).sum()), int(error[whole].max()),
                           int(reached.sum()), count, share,
                           float(readable[reached].mean()))
