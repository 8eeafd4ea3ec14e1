"""std140 packing of pyshade's uniform blocks (``shaders/interface/uniform_blocks.glsl``).

A host app that embeds pyshade's shaders fills three uniform buffers and binds them:

==================  =======  =====================================================
block               binding  contents (byte offsets)
==================  =======  =====================================================
``PyshadeLights``   0        ``Light u_lights[N]``, stride 128: position 0, type 12
                             (int), direction 16, spot_cos_cutoff 28, ambient 32,
                             spot_exponent 44, diffuse 48, specular 64, attenuation 80,
                             unit_direction 96, halfway 112 (both derived: pack_lights
                             computes them from the light and the view direction)
``PyshadeMaterial`` 1        ``Material u_material``, 64 bytes: ambient (rho_a) 0,
                             shininess 12, diffuse 16, specular 32, emission 48
``PyshadeFrame``    2        ``u_eye`` 0, ``u_view_direction`` 16 (unit length),
                             ``u_global_ambient`` 32; 48 bytes
==================  =======  =====================================================

The numbers are the std140 rules applied to the structs (vec3 aligned to 16 bytes, a
scalar packed into the vec3's last 4); ``tests/gpu/test_embedding.py`` checks them against
the offsets the GL driver reports.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from ..scene import Light, Material
from ..scene.vectors import HALFWAY_EPSILON, normalized, unit_sum
from ..variant.switch_table import LIGHT_TYPE_IDS

BINDINGS = {"PyshadeLights": 0, "PyshadeMaterial": 1, "PyshadeFrame": 2}

LIGHT_DTYPE = np.dtype({
    "names": ["position", "type", "direction", "spot_cos_cutoff", "ambient", "spot_exponent",
              "diffuse", "specular", "attenuation", "unit_direction", "halfway"],
    "formats": ["3<f4", "<i4", "3<f4", "<f4", "3<f4", "<f4", "3<f4", "3<f4", "3<f4", "3<f4",
                "3<f4"],
    "offsets": [0, 12, 16, 28, 32, 44, 48, 64, 80, 96, 112],
    "itemsize": 128,
})
MATERIAL_DTYPE = np.dtype({
    "names": ["ambient", "shininess", "diffuse", "specular", "emission"],
    "formats": ["3<f4", "<f4", "3<f4", "3<f4", "3<f4"],
    "offsets": [0, 12, 16, 32, 48],
    "itemsize": 64,
})
FRAME_DTYPE = np.dtype({
    "names": ["eye", "view_direction", "global_ambient"],
    "formats": ["3<f4", "3<f4", "3<f4"],
    "offsets": [0, 16, 32],
    "itemsize": 48,
})


def pack_lights(lights: Sequence[Light], count: int | None = None, *,
                view_direction: npt.ArrayLike | None) -> bytes:
    """``PyshadeLights`` for ``lights`` (directional, point, spot), padded with zeroed
    (dark) lights to ``count`` entries, the block's array size.

    ``view_direction`` is the frame's direction toward the eye (``u_view_direction``) for
    an infinite viewer, or None for a local viewer. Each light also carries what the
    shaders would otherwise recompute per fragment: ``unit_direction =
    safe_normalize(direction)`` and, for a directional light under an infinite viewer,
    ``halfway = unit_halfway(unit_direction, safe_normalize(view_direction))``, the
    halfway vector it has at every point (pyshade.scene.vectors computes both, the math of
    the twin's functions of those names). With None
    ``halfway`` is 0: a local viewer's halfway vectors vary per point and are computed
    there, so the block need not change when only the camera moves.
    """
    count = len(lights) if count is None else count
    if len(lights) > count:
        raise ValueError(f"{len(lights)} lights do not fit a block of {count}")
    view = None if view_direction is None else normalized(view_direction)
    packed: npt.NDArray[np.void] = np.zeros(count, LIGHT_DTYPE)
    for i, light in enumerate(lights):
        if light.type == "ambient":
            raise ValueError("ambient lights go into PyshadeFrame's u_global_ambient")
        unit_direction = normalized(light.direction)
        halfway = (unit_sum(unit_direction, view, HALFWAY_EPSILON)
                   if light.type == "directional" and view is not None else np.zeros(3))
        packed[i] = (light.position, LIGHT_TYPE_IDS[light.type], light.direction,
                     light.spot_cos_cutoff, light.ambient, light.spot_exponent,
                     light.diffuse, light.specular, light.attenuation, unit_direction,
                     halfway)
    return packed.tobytes()


def pack_material(material: Material) -> bytes:
    """``PyshadeMaterial`` for ``material`` (rho_a resolved: ambient, else diffuse)."""
    packed = np.zeros(1, MATERIAL_DTYPE)
    packed[0] = (material.rho_a, material.shininess, material.diffuse, material.specular,
                 material.emission)
    return packed.tobytes()


def pack_frame(eye: npt.ArrayLike, view_direction: npt.ArrayLike,
               global_ambient: npt.ArrayLike) -> bytes:
    """``PyshadeFrame``: the eye, the unit direction toward it (normalised here: the
    shaders use an infinite viewer's direction as given), the global ambient."""
    packed = np.zeros(1, FRAME_DTYPE)
    packed[0] = (np.asarray(eye, np.float32), normalized(view_direction).astype(np.float32),
                 np.asarray(global_ambient, np.float32))
    return packed.tobytes()
