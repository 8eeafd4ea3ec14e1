"""The page's environment map: the scene's environment as the renderer uploads it
(pyshade.gpu.textures: a float32 RGBA cube, nearest or linear filtered, one cube for
every orientation, which turns the lookup only), carried as its six faces' texels.

Faces go +x, -x, +y, -y, +z, -z, each's first row t = 0, as ``environment_faces`` gives
them and WebGL2's ``texImage2D`` takes them. WebGL2 filters cube maps across faces
(seamless, always on in ES 3.00), where GL 3.30 by default and the twin filter within a
face; with "nearest" the two agree, and "bilinear" differs only on reflected rays within
half a texel of a face's edge.
"""

from __future__ import annotations

import base64
from typing import Any

import numpy as np

from ..gpu.units import ENVIRONMENT_UNIT
from ..render.draw.matrices import matrix_bytes
from ..scene import Scene
from ..scene.texels import environment_faces


def environment_payload(scene: Scene) -> dict[str, Any] | None:
    """The cube's face size, texels (base64 float32, (6, N, N, 4)), filter, texture unit
    and ``u_environment_orientation`` (world to map directions, float32 column-major);
    None for a scene without an environment."""
    environment = scene.environment
    if environment is None:
        return None
    faces = environment_faces(environment.unoriented())
    return {
        "size": int(faces.shape[1]),
        "texels": _b64(np.ascontiguousarray(faces, "<f4").tobytes()),
        "filter": environment.filter,
        "unit": ENVIRONMENT_UNIT,
        "orientation": _b64(matrix_bytes(np.asarray(environment.orientation, np.float64))),
    }


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")
