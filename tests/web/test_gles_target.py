"""The gles300 target: the same switch table's variants as GLSL ES 3.00, compiled and
linked by a real WebGL2 (headless Chromium), and what ES cannot draw refused by name."""

from __future__ import annotations

import json

import pytest

from pyshade import shader_source
from pyshade.errors import ShaderCompileError, UnknownNameError
from pyshade.variant.gles import gles_refusals
from pyshade.variant.source import ShaderFeatures

from ..support.browser import Browser
from ..variant.test_switch_table import SAMPLE

# Compiles each {vertex, fragment} pair and links it; answers the failures with the log.
# The clip-plane variants (a mirror's reflection pass) need WEBGL_clip_cull_distance
# enabled first, as a host enables it (pyshade.variant.gles).
COMPILE_ALL = """(sources) => {
  const gl = document.createElement("canvas").getContext("webgl2");
  if (!gl) return ["no WebGL2 context"];
  if (!gl.getExtension("WEBGL_clip_cull_distance")) return ["no WEBGL_clip_cull_distance"];
  const failures = [];
  sources.forEach((source, index) => {
    const program = gl.createProgram();
    for (const [type, text] of [[gl.VERTEX_SHADER, source.vertex],
                                [gl.FRAGMENT_SHADER, source.fragment]]) {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, text);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        failures.push(index + ": " + gl.getShaderInfoLog(shader));
      }
      gl.attachShader(program, shader);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      failures.push(index + ": link: " + gl.getProgramInfoLog(program));
    }
  });
  return failures;
}"""


def test_the_es_header_and_no_geometry_stage() -> None:
    for shading in ("wireframe", "flat", "gouraud", "phong"):
        source = shader_source(shading=shading, target="gles300")
        for text in (source.vertex, source.fragment):
            assert text.splitlines()[:3] == ["#version 300 es", "precision highp float;",
                                             "precision highp int;"]
        assert source.geometry is None and source.target == "gles300"
    flat = shader_source(shading="flat", target="gles300")
    assert {"in_corner0", "in_corner1", "in_corner2"} <= set(flat.attributes)
    assert "in_barycentric" in shader_source(shading="wireframe", target="gles300").attributes
    # The default target is unchanged: GLSL 3.30 core, flat shading's geometry stage.
    desktop = shader_source(shading="flat")
    assert desktop.vertex.startswith("#version 330 core") and desktop.geometry is not None


@pytest.mark.parametrize(("features", "named"), [
    (ShaderFeatures.uber_program(), "the uber program"),
    (ShaderFeatures(surface_outputs=True), "surface outputs"),
    (ShaderFeatures(shading="wireframe", lit_edges=True), "lit wireframe edges"),
])
def test_what_es_cannot_draw_is_refused_by_name(features: ShaderFeatures, named: str) -> None:
    assert any(refused.startswith(named) for refused in gles_refusals(features))
    with pytest.raises(ShaderCompileError, match=r"GLSL ES 3.00 \(WebGL2\) cannot draw"):
        shader_source(features, target="gles300")
    shader_source(features)  # the desktop target draws it


def test_clip_planes_name_webgl2s_clip_distance_extension() -> None:
    # A mirror's reflection pass writes gl_ClipDistance: ES 3.00 lacks it, WebGL2 has it
    # through WEBGL_clip_cull_distance, which the stages name right after #version (the
    # variants of the sample that clip compile and link below).
    for shading in ("wireframe", "flat", "gouraud", "phong"):
        features = ShaderFeatures(shading=shading, clip_plane=True)  # type: ignore[arg-type]
        assert gles_refusals(features) == []
        source = shader_source(features, target="gles300")
        assert source.vertex.splitlines()[:2] == ["#version 300 es",
                                                  "#extension GL_ANGLE_clip_cull_distance : "
                                                  "require"]
        assert "gl_ClipDistance[0]" in source.vertex
    plain = shader_source(ShaderFeatures(shading="phong"), target="gles300")
    assert "#extension" not in plain.vertex
    mirror = shader_source(ShaderFeatures(shading="phong", mirror=True), target="gles300")
    assert "u_mirror_image" in mirror.fragment


def test_an_unknown_target_is_named() -> None:
    with pytest.raises(UnknownNameError, match=r"unknown shader target 'gles310'.*allowed: "
                                               r"'glsl330', 'gles300'"):
        shader_source(target="gles310")  # type: ignore[arg-type]


def test_every_sampled_variant_es_accepts_compiles_and_links_in_webgl2(browser: Browser
                                                                       ) -> None:
    accepted = [f for f in SAMPLE if not gles_refusals(f)]
    assert len(accepted) > 60  # shadows, maps, alpha modes, gl21, ... not just the basics
    sources = [{"vertex": s.vertex, "fragment": s.fragment}
               for s in (shader_source(f, target="gles300") for f in accepted)]
    failures = browser.evaluate_page("<html></html>", f"({COMPILE_ALL})({json.dumps(sources)})")
    named = [f"{accepted[int(f.split(':')[0])]}: {f}" for f in failures]
    assert named == []
