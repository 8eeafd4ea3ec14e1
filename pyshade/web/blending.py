"""What the page needs to draw an object as ``pyshade render`` orders and blends it
(pyshade.plan.draw_order): its alpha mode, opacity and cut-off, and for a blended object
what the viewer sorts by for the current eye.

Opaque and masked objects are drawn first in scene order, writing depth; blended ones
follow farthest first by the distance from the eye to the centre of their world bounding
box (``draw_order.world_centre``, camera-independent, so computed here once), and within
an object face by face farthest first by the view depth of each face's centroid. The eye
moves in the viewer (orbit, pan, zoom), so the viewer sorts; it sorts the faces by the
world positions of their corners in float64, as ``pyshade.render.draw.blend`` computes
them, so its order is the renderer's for the same eye.
"""

from __future__ import annotations

import base64
from typing import Any

import numpy as np

from ..plan.draw_order import world_centre
from ..scene import SceneObject


def blend_payload(obj: SceneObject) -> dict[str, Any]:
    """The object's ``alpha_mode`` (as its material gives it; wireframe is drawn opaque
    whatever it is, which the viewer applies per shading), ``u_alpha`` (the opacity),
    ``u_alpha_cutoff``, and for a blended material ``centre`` (its world bounding box's)
    and ``world_corners`` (base64 float64, corner k of face f at row 3f + k)."""
    material = obj.material
    payload: dict[str, Any] = {"alpha_mode": material.alpha_mode,
                               "u_alpha": float(material.opacity),
                               "u_alpha_cutoff": float(material.alpha_cutoff)}
    if material.alpha_mode == "blend":
        model = obj.model_matrix()  # the mesh origin too
        positions = np.asarray(obj.mesh.positions).astype(np.float64)
        world = positions @ model[:3, :3].T + model[:3, 3]
        corners = world[np.asarray(obj.mesh.faces, np.intp)].reshape(-1, 3)
        payload["centre"] = [float(c) for c in world_centre(obj)]
        payload["world_corners"] = base64.b64encode(
            np.ascontiguousarray(corners, "<f8").tobytes()).decode("ascii")
    return payload
