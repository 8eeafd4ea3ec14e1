"""The GLSL ES 3.00 (WebGL2) target: the same library and switch table, another header.

A variant for ``target="gles300"`` is assembled from the same ``shaders/`` files and the
same ``#define`` lines as the GLSL 3.30 core one; only the header differs (``#version 300
es`` and precision statements, ES having no default float precision in the fragment
stage) and the programs that need what ES 3.00 lacks:

- flat shading has no geometry stage: ``programs/flat_shading_es.vert`` lights each face
  in the vertex stage from the face's three corners (per-face vertices) into ``flat``
  varyings, and ``programs/flat_shading.frag`` reads them unchanged;
- unlit wireframe edges have no polygon-line mode: ``programs/wireframe_es.*`` fill the
  triangles and keep the pixels within half a pixel of an edge (barycentric coordinates).

Clip planes (the planar mirror's reflection pass) write ``gl_ClipDistance``, which ES
3.00 lacks and WebGL2 gives through the ``WEBGL_clip_cull_distance`` extension: such a
variant's stages name it (``#extension GL_ANGLE_clip_cull_distance : require``), and a
host enables it (``gl.getExtension``) before compiling them.

What ES 3.00 cannot express is refused by name (:func:`gles_refusals`): the surface
outputs (``gl_PrimitiveID``), lit wireframe edges (polygon-line mode) and the uber
program (its flat shading is a geometry stage).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal

from ..errors import ShaderCompileError
from .source import STAGES, AssembledSource, ShaderFeatures, assemble, shader_root

Target = Literal["glsl330", "gles300"]
TARGETS: tuple[Target, ...] = ("glsl330", "gles300")
# ES 3.00 fragment stages have no default float precision; highp everywhere keeps the
# arithmetic the float32 of the desktop target (WebGL2 requires highp in both stages).
GLES_HEADER = (
    "#version 300 es",
    "precision highp float;",
    "precision highp int;",
    "precision highp sampler2D;",
    "precision highp samplerCube;",
    "precision highp sampler2DShadow;",
)
# gl_ClipDistance in WebGL2 (the WEBGL_clip_cull_distance extension's GLSL name).
CLIP_DISTANCE_EXTENSION = "#extension GL_ANGLE_clip_cull_distance : require"
# The ES programs that replace a GLSL 3.30 one, per stage (absent: the same file).
_ES_PROGRAMS = {
    ("flat_shading", "vert"): "flat_shading_es.vert",
    ("flat_shading", "geom"): None,
    ("wireframe", "vert"): "wireframe_es.vert",
    ("wireframe", "frag"): "wireframe_es.frag",
}


def gles_refusals(features: ShaderFeatures) -> list[str]:
    """What of ``features`` GLSL ES 3.00 cannot draw, each named with the reason (empty:
    the variant has an ES form)."""
    refused = []
    if features.uber:
        refused.append("the uber program (its flat shading is a geometry stage; ES 3.00 "
                       "has none: draw specialised variants)")
    if features.surface_outputs or features.outputs:
        refused.append("surface outputs (they write gl_PrimitiveID, which ES 3.00 "
                       "fragment stages lack)")
    if features.shading == "wireframe" and features.lit_edges:
        refused.append("lit wireframe edges (drawn in polygon-line mode, which ES 3.00 "
                       "lacks; unlit edges are drawn from barycentric coordinates)")
    return refused


def gles_program_files(features: ShaderFeatures,
                       root: Path | None = None) -> dict[str, str]:
    """The file under ``programs/`` of each stage of the ES form: {"vertex_shader": ...}."""
    root = root or shader_root()
    files = {}
    for suffix, stage in STAGES:
        default = f"{features.program}.{suffix}"
        name = _ES_PROGRAMS.get((features.program, suffix), default)
        if name is not None and (root / "programs" / name).is_file():
            files[stage] = name
    return files


@lru_cache(maxsize=256)
def gles_sources(features: ShaderFeatures,
                 root: Path | None = None) -> dict[str, AssembledSource]:
    """The GLSL ES 3.00 stages of a variant: {"vertex_shader": ..., "fragment_shader": ...}.

    Raises :class:`ShaderCompileError` naming what ES 3.00 cannot draw."""
    refused = gles_refusals(features)
    if refused:
        raise ShaderCompileError(
            "GLSL ES 3.00 (WebGL2) cannot draw " + "; ".join(refused)
            + ": leave these out of the scene or use the default target, glsl330")
    root = root or shader_root()
    defines = features.defines()
    header: tuple[str, ...] = GLES_HEADER
    if features.clip_plane:  # right after #version: before any other token
        header = (GLES_HEADER[0], CLIP_DISTANCE_EXTENSION, *GLES_HEADER[1:])
    return {stage: assemble(f"programs/{name}", defines, root, header=header)
            for stage, name in gles_program_files(features, root).items()}
