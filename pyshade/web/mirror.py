"""The page's planar mirror: the reflection pass as ``pyshade render`` draws it
(pyshade.plan.mirror_pass, pyshade.render.draw.mirror): every other object and every
light reflected in the mirror's plane (``Scene.mirrored``), seen from the same camera,
cut at the plane, drawn into a float image the mirror's Phong variant reads a texel of
per pixel.

ES 3.00 has no ``gl_ClipDistance``; WebGL2 gives it through the
``WEBGL_clip_cull_distance`` extension, which the reflection pass's variants name
(pyshade.variant.gles). The mirrored scene does not depend on the camera (the reflection
x' = x - 2 (n.x + d) n is the same whichever side n points to); the plane that keeps
what lies behind the mirror does: the viewer turns it toward the current eye. Carried
per mirrored object: which scene object it reflects (its buffers and material are that
one's), its reflected matrices, blend data and variants; for the pass: its lights block,
the shadow maps' lookups through the reflection and the environment turned by it.
"""

from __future__ import annotations

import base64
from typing import Any

import numpy as np

from ..gpu.std140 import pack_lights
from ..gpu.units import MIRROR_UNIT
from ..plan import mirror_pass, shadow_passes
from ..render.draw.matrices import matrix_bytes, model_matrices
from ..scene import Scene
from .blending import blend_payload


def mirror_payload(scene: Scene, infinite_viewer: bool) -> dict[str, Any] | None:
    """The reflection pass of ``scene``'s planar mirror (None without one): ``plane``
    (keep dot(plane, (x, 1)) >= 0, for the scene's eye), ``mirror`` (the mirror's index),
    ``lights`` (the reflected lights' block), ``shadow_lookups``, ``environment_orientation``
    and ``objects``."""
    from .payload import web_variants

    mirror = mirror_pass(scene)
    if mirror is None:
        return None
    mirrored = mirror.scene
    lights = mirrored.directed_lights()
    objects = []
    for i, obj in enumerate(mirrored.objects):
        model, normal_matrix, winding = model_matrices(obj.transform, obj.mesh.origin)
        objects.append({
            # mirrored.objects is scene.objects without the mirror, in order.
            "source": i if i < mirror.mirror_index else i + 1,
            "u_model": _b64(model), "u_normal_matrix": _b64(normal_matrix),
            "u_winding_sign": winding, **blend_payload(obj),
            **web_variants(mirrored, obj, "mirror")})
    environment = mirrored.environment
    return {
        "plane": [float(c) for c in mirror.plane],
        "mirror": mirror.mirror_index,
        "unit": MIRROR_UNIT,
        "lights": _b64(pack_lights(
            lights, max(len(lights), 1),
            view_direction=scene.camera.view_direction() if infinite_viewer else None)),
        "shadow_lookups": [_b64(matrix_bytes(mirror.shadow_lookup(shadow)))
                           for shadow in shadow_passes(scene)],
        "environment_orientation": None if environment is None else _b64(matrix_bytes(
            np.asarray(environment.orientation, np.float64))),
        "objects": objects,
    }


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


