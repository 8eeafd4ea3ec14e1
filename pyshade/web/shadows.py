"""The page's shadow maps: each shadow-casting light's depth pass as ``pyshade render``
draws it (pyshade.plan.shadow_passes, pyshade.render.draw.shadow), carried as its views,
lookup matrix, bias, PCF texel size and casters.

A directional or spot light's map is one ``shadow_map_size`` square view; a point
light's is six 90-degree cube faces as a 3 x 2 grid of tiles in one 2D depth texture,
which ``shadow/point_shadow_visibility.glsl`` reads, so the page needs no cube shadow
sampler. The maps depend on the lights and the objects, not on the camera: the viewer
draws them once. Matrices travel as the float32 column-major bytes the renderer uploads.
"""

from __future__ import annotations

import base64
from typing import Any

from ..gpu.units import FIRST_SHADOW_UNIT
from ..plan import SHADOW_FEATURES, shadow_passes
from ..render.draw.matrices import matrix_bytes
from ..scene import Scene
from ..variant.gles import gles_sources


def shadow_payload(scene: Scene) -> dict[str, Any] | None:
    """The depth program's ES stages and one entry per shadow map (in the order the
    variants read them, ``u_shadow_map_k``): its size, face size, views (matrix and the
    tile's lower-left corner), texture unit, lookup, ``depth_range``, ``bias``, ``slope_bias`` (the
    depth pass's polygon offset factor), ``texel`` and the casters (object indices);
    None for a scene without a shadow-casting light."""
    passes = shadow_passes(scene)
    if not passes:
        return None
    stages = gles_sources(SHADOW_FEATURES)
    return {
        "program": {"vertex": stages["vertex_shader"].text,
                    "fragment": stages["fragment_shader"].text},
        "maps": [{
            "size": list(shadow.map_size), "face_size": shadow.face_size,
            "unit": FIRST_SHADOW_UNIT + shadow.index,
            "views": [{"matrix": _b64(matrix_bytes(matrix)), "corner": list(corner)}
                      for matrix, corner in shadow.views],
            "lookup": _b64(matrix_bytes(shadow.lookup)),
            "depth_range": [float(v) for v in shadow.depth_range],
            "bias": float(shadow.light.shadow_bias),
            "slope_bias": float(shadow.light.shadow_slope_bias),
            "texel": 1.0 / shadow.face_size,
            "casters": [draw.index for draw in shadow.draws],
        } for shadow in passes],
    }


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")
