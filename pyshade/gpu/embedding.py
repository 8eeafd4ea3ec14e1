"""pyshade's shaders for a host app: ready-to-compile sources and the interface to bind.

>>> from pyshade.gpu.embedding import shader_source
>>> source = shader_source(shading="phong", light_types=("directional", "point"))
>>> source.vertex.splitlines()[0], sorted(source.blocks)
('#version 330 core', ['PyshadeFrame', 'PyshadeLights', 'PyshadeMaterial'])

A host app compiles ``vertex`` (and ``geometry`` when not None) and ``fragment``, binds
the vertex attributes and plain uniforms below, binds the three uniform blocks to their
binding points and fills them with :mod:`pyshade.gpu.std140`. ``examples/viewer.py`` does
exactly that in a glfw window.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, get_args

from ..errors import UnknownNameError
from ..scene.model.types import AlphaMode, Shading, SpecularModel
from ..variant.gles import TARGETS, Target, gles_sources
from ..variant.source import ShaderFeatures, variant_sources
from ..variant.switch_table import LIGHT_TYPE_IDS
from .std140 import BINDINGS

ATTRIBUTES: dict[str, str] = {
    "in_position": "vec3: object-space vertex position",
    "in_normal": "vec3: object-space vertex normal (flat shading ignores it)",
}
UNIFORMS: dict[str, str] = {
    "u_model": "mat4: object to world",
    "u_normal_matrix": "mat3: inverse transpose of u_model's upper 3 x 3",
    "u_view_projection": "mat4: world to clip (projection x view)",
    "u_alpha": "float, with alpha_mode mask or blend: the material's opacity (alpha = "
               "u_alpha x texel alpha x opacity texel x vertex alpha); opaque variants "
               "write alpha 1 and do not have it",
    "u_alpha_cutoff": "float, with alpha_mode mask: fragments with alpha below it are "
                      "discarded",
    "u_winding_sign": "float: sign(det(u_model)); flat shading flips the face normal by it",
    "u_edge_color": "vec3: unlit wireframe edges' colour",
    "u_object_id": "int: written to the surface outputs (object id - 1)",
    "u_cull_winding": "float, optional (flat shading's geometry stage): 0, the default, "
                      "lights every face; with GL_CULL_FACE on, 1 (GL_BACK) or -1 "
                      "(GL_FRONT) skips faces GL will cull before lighting them",
    "u_viewport_half": "vec2, with u_cull_winding: half the viewport's width and height",
}
# The GLSL ES 3.00 forms draw flat shading and wireframe edges from per-face vertices
# (no vertex shared between faces), each carrying what a geometry stage would have seen.
GLES_FLAT_ATTRIBUTES: dict[str, str] = {
    "in_corner0": "vec3, flat shading (gles300): the face's first corner, object space, "
                  "the same on the face's three vertices",
    "in_corner1": "vec3, flat shading (gles300): the face's second corner",
    "in_corner2": "vec3, flat shading (gles300): the face's third corner",
}
GLES_WIREFRAME_ATTRIBUTES: dict[str, str] = {
    "in_barycentric": "vec3, wireframe (gles300): (1,0,0), (0,1,0), (0,0,1) on a face's "
                      "corners in order",
}


@dataclass(frozen=True)
class ShaderSource:
    """The sources of one variant (GLSL 3.30 core, or GLSL ES 3.00 with ``target``
    "gles300") and what the host must bind."""

    vertex: str
    fragment: str
    geometry: str | None
    features: ShaderFeatures
    attributes: dict[str, str] = field(default_factory=lambda: dict(ATTRIBUTES))
    uniforms: dict[str, str] = field(default_factory=lambda: dict(UNIFORMS))
    blocks: dict[str, int] = field(default_factory=lambda: dict(BINDINGS))
    target: Target = "glsl330"

    def program_kwargs(self) -> dict[str, str]:
        """Keyword arguments for ``moderngl.Context.program``."""
        kwargs = {"vertex_shader": self.vertex, "fragment_shader": self.fragment}
        if self.geometry is not None:
            kwargs["geometry_shader"] = self.geometry
        return kwargs


def _check_names(features: ShaderFeatures) -> None:
    """Each named field of ``features`` is one of its allowed names (else one
    UnknownNameError with a did-you-mean, before any source is assembled)."""
    named = (("shading", features.shading, Shading),
             ("specular_model", features.specular_model, SpecularModel),
             ("alpha_mode", features.alpha_mode, AlphaMode))
    for what, name, allowed in named:
        if name not in get_args(allowed):
            raise UnknownNameError(what, name, get_args(allowed))
    # Ambient lights are summed on the host, so a variant loops only on these.
    for kind in features.light_types:
        if kind not in LIGHT_TYPE_IDS:
            raise UnknownNameError("light type in light_types", kind, LIGHT_TYPE_IDS)


def shader_source(features: ShaderFeatures | None = None, *, target: Target = "glsl330",
                  **fields: Any) -> ShaderSource:
    """The sources of a variant: ``ShaderFeatures(...)`` or its fields as keywords.

    ``target`` "glsl330" (the default) is GLSL 3.30 core; "gles300" is GLSL ES 3.00 for
    WebGL2 (pyshade.variant.gles: no geometry stage, so flat shading and wireframe take
    per-face vertices with the attributes listed; what ES cannot draw raises
    ShaderCompileError naming it). Unlit wireframe edges in GLSL 3.30 need the host to
    draw in polygon-line mode after a depth-only fill (see
    ``pyshade.render.draw``); the other shading models are plain triangle draws.
    """
    if target not in TARGETS:
        raise UnknownNameError("shader target", target, TARGETS)
    if features is None:
        features = ShaderFeatures(**fields)
    elif fields:
        raise TypeError("give a ShaderFeatures or its fields, not both")
    _check_names(features)
    stages = variant_sources(features) if target == "glsl330" else gles_sources(features)
    geometry = stages.get("geometry_shader")
    attributes = dict(ATTRIBUTES)
    if target == "gles300" and features.program == "flat_shading":
        attributes.update(GLES_FLAT_ATTRIBUTES)
    if target == "gles300" and features.program == "wireframe":
        attributes.update(GLES_WIREFRAME_ATTRIBUTES)
    if features.uv:
        attributes["in_uv"] = "vec2: texture coordinates, (0, 0) at the image's bottom left"
    uniforms = dict(UNIFORMS)
    if features.vertex_colors:
        attributes["in_color"] = "vec4: linear RGBA in [0, 1]; RGB multiplies rho_a and rho_d"
    if features.vertex_colored_specular or features.uber:
        uniforms["u_vertex_color_specular"] = (
            "vec3, with vertex_colored_specular: the part k of rho_s that in_color's RGB c "
            "multiplies, rho_s' = rho_s + k (c - 1) (Material.vertex_color_specular)")
    return ShaderSource(stages["vertex_shader"].text, stages["fragment_shader"].text,
                        geometry.text if geometry else None, features, attributes,
                        uniforms, target=target)
