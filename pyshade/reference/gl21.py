"""The NumPy twin of ``shaders/lighting/gl21_light_sum.glsl``: OpenGL 2.1's lighting,
and of ``gl21_color_interpolation.glsl``: glShadeModel's GL_FLAT.

Same name, argument order and comments as the GLSL; vectorised over vertices.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from ..scene import Light, Material
from .lighting import (
    ArrayLike,
    _dot,
    _length,
    _vec,
    attenuation,
    light_vector,
    safe_normalize,
    safe_pow,
    spot_factor,
)

Array = npt.NDArray[np.float64]


def gl21_light_sum(P: ArrayLike, n: ArrayLike, eye_vector: ArrayLike, material: Material,
                   global_ambient: ArrayLike,
                   lights: Sequence[Light]) -> tuple[Array, Array]:
    """(primary, secondary) colours of GL 2.1's lighting equation, section 2.14.1.

    primary   = e_cm + a_cm a_cs + sum_i att_i spot_i (a_cm a_cli + (n . VP_i) d_cm d_cli)
    secondary = sum_i att_i spot_i f_i (n . h_i)^s_rm s_cm s_cli
    with VP_i toward the light, h_i = VP_i + VP_e, f_i = [n . VP_i > 0], dots clamped at 0.
    """
    P = _vec(P)
    unit_n = safe_normalize(n)
    VP_e = safe_normalize(eye_vector)
    primary = np.broadcast_to(_vec(material.emission) + _vec(material.rho_a)
                              * _vec(global_ambient), P.shape).copy()
    secondary = np.zeros_like(P)
    for light in lights:
        s = light_vector(light, P)
        VP = safe_normalize(s)
        factor = (attenuation(light, _length(s)) * spot_factor(light, s))[..., None]
        n_dot_VP = np.maximum(_dot(unit_n, VP), 0.0)
        h = safe_normalize(VP + VP_e)
        f = (n_dot_VP > 0.0).astype(np.float64)
        n_dot_h = np.maximum(_dot(unit_n, h), 0.0)
        primary += factor * (_vec(material.rho_a) * _vec(light.ambient)
                             + n_dot_VP[..., None] * _vec(material.diffuse)
                             * _vec(light.diffuse))
        secondary += factor * (f * safe_pow(n_dot_h, material.shininess))[..., None] \
            * _vec(material.specular) * _vec(light.specular)
    return primary, secondary


# GL_LAST_VERTEX_CONVENTION, OpenGL's default: a GL_TRIANGLES triangle's provoking vertex
# is its third (OpenGL 3.2 core, table 2.12; OpenGL 2.1 names the last vertex too).
PROVOKING_VERTEX = 2


def gl21_flat_color(vertex_colors: ArrayLike, triangles: npt.ArrayLike) -> Array:
    """GL_FLAT: every fragment of triangle (i0, i1, i2) takes the provoking vertex i2's
    lit (and clamped) colour, whatever its weights. ``triangles`` (n, 3) holds each
    fragment's source triangle, before clipping: a triangle the near plane cuts keeps
    its provoking vertex's colour, as GL specifies."""
    result: Array = _vec(vertex_colors)[np.asarray(triangles)[:, PROVOKING_VERTEX]]
    return result


def gl21_vertex_color(primary: ArrayLike, secondary: ArrayLike, *,
                      separate_specular: bool) -> tuple[Array, Array]:
    """GL's per-vertex colour clamp: both colours separately, or their sum as one."""
    primary, secondary = _vec(primary), _vec(secondary)
    if separate_specular:
        return np.clip(primary, 0.0, 1.0), np.clip(secondary, 0.0, 1.0)
    return np.clip(primary + secondary, 0.0, 1.0), np.zeros_like(secondary)
