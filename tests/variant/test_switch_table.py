"""The switch table (pyshade.variant.switch_table) against the GLSL that reads it.

The expectations come from the shaders, not from the table: features.glsl says which
define a uniform stands for and what a missing define means, light.glsl, alpha_test.glsl
and shading_models.glsl give the ids. A specialised variant and the uber program drawing
the same object must then make the same choices.
"""

from __future__ import annotations

import random
import re
from dataclasses import fields, replace
from typing import Any

import moderngl
import pytest

from pyshade.render import Renderer
from pyshade.scene import MAX_SHADOW_LIGHTS
from pyshade.variant.report import set_switches, set_uniform
from pyshade.variant.source import ShaderFeatures, shader_root, variant_sources
from pyshade.variant.switch_table import SWITCHES, report_features, uber_uniforms

from ..support import glsl_names as glsl

FEATURES_GLSL = glsl.code("interface/features.glsl")
# The choices a sample of features draws from (bool fields: both values).
CHOICES: dict[str, list[Any]] = {
    "shading": ["wireframe", "flat", "gouraud", "phong"],
    "light_types": [(), ("directional",), ("point", "spot"),
                    ("spot", "directional", "directional", "point")],
    "specular_model": ["phong", "blinn"],
    "alpha_mode": ["opaque", "mask", "blend"],
    "shadows": [(), ((0, 1, False),), ((2, 3, True), (0, 5, False)),
                ((0, 1, False), (1, 3, True), (2, 5, False), (3, 1, True))],
    "outputs": [(), ("position",), ("normal", "uv", "depth", "mask")],
}
PROGRAM_CHOICES = {"uber", "shadow_pass"}  # fields that pick a program, no switch


def _sample() -> list[ShaderFeatures]:
    """Every field away from its default, then seeded mixtures (never an environment
    reflection and a mirror at once: features_for gives an object one or the other)."""
    base = ShaderFeatures()
    sample = []
    for f in fields(ShaderFeatures):
        if f.name in CHOICES:
            sample += [replace(base, **{f.name: value}) for value in CHOICES[f.name]]
        elif f.name not in PROGRAM_CHOICES:
            sample.append(replace(base, **{f.name: not f.default}))
    rng = random.Random(17)
    while len(sample) < 300:
        chosen = {f.name: rng.choice(CHOICES[f.name]) if f.name in CHOICES else rng.random() < .4
                  for f in fields(ShaderFeatures) if f.name not in PROGRAM_CHOICES}
        if not (chosen["reflection"] and chosen["mirror"]):
            sample.append(ShaderFeatures(**chosen).with_outputs(chosen["outputs"]))
    return sample


SAMPLE = _sample()


def _defines(features: ShaderFeatures) -> dict[str, str]:
    """name -> value ("" for a bare name); a function-like macro by its name."""
    split = (re.match(r"(\w+)(\([^)]*\))?\s*(.*)$", d) for d in features.defines())
    return {m.group(1): m.group(3) for m in split if m}


def _glsl_value(text: str) -> bool | int:
    """A GLSL literal: true, false or an integer."""
    return {"true": True, "false": False}[text] if text in ("true", "false") else int(text)


def _ints(listed: str) -> list[int]:
    """``int[3](1, 2, 0)`` (and a trailing ``[j]``) -> [1, 2, 0]."""
    inner = re.match(r"int\[\d+\]\(([^)]*)\)", listed)
    assert inner, listed
    return [int(x) for x in inner.group(1).split(",")]


def test_every_features_field_has_one_row() -> None:
    owners = [name for row in SWITCHES for name in row.fields]
    assert sorted(owners) == sorted(f.name for f in fields(ShaderFeatures)), \
        "each ShaderFeatures field belongs to exactly one row of the switch table's SWITCHES"
    labels = [row.label for row in SWITCHES]
    assert len(set(labels)) == len(labels), "two rows report under one label"


@pytest.mark.parametrize("features", SAMPLE, ids=[str(i) for i in range(len(SAMPLE))])
def test_a_variant_and_the_uber_program_make_the_same_choices(features: ShaderFeatures) -> None:
    """Each define's value (features.glsl's default where it is not written) equals the
    uniform features.glsl reads in its place; PYSHADE_WITH_X is written where u_with_x
    is true; the lights, shadow maps and outputs agree entry by entry."""
    defines = _defines(features)
    uniforms = dict(uber_uniforms(features, len(features.light_types)))
    checked = set()
    defaults = glsl.defaults(FEATURES_GLSL)
    for define, uniform in glsl.aliases(glsl.uber_block(FEATURES_GLSL)).items():
        if define == "PYSHADE_LIGHT_COUNT":
            continue  # the lights, below
        value = defines.get(define, defaults.get(define))
        if value is not None:  # else written only with its group's head (texture)
            assert _glsl_value(value) == uniforms[uniform], (define, uniform)
            checked.add(define)
    for uniform in glsl.uniforms(glsl.uber_block(FEATURES_GLSL)):
        if uniform.startswith("u_with_"):
            define = "PYSHADE_WITH_" + uniform.removeprefix("u_with_").upper()
            assert (define in defines) == uniforms[uniform], (define, uniform)
            checked.add(define)
    light_ids = glsl.int_constants(glsl.code("interface/light.glsl"), "LIGHT")
    types = [light_ids[t] for t in features.light_types] or [light_ids["directional"]]
    assert int(defines["PYSHADE_NUM_LIGHTS"]) == len(types)
    assert _ints(defines["PYSHADE_LIGHT_TYPE"]) == types
    assert uniforms["u_light_count"] == len(features.light_types)
    checked |= {"PYSHADE_NUM_LIGHTS", "PYSHADE_LIGHT_TYPE"}
    count = uniforms["u_shadow_count"]
    assert int(defines.get("PYSHADE_NUM_SHADOWS", 0)) == count == len(features.shadows)
    if count:
        assert _ints(defines["PYSHADE_SHADOW_LIGHTS"]) == list(uniforms["u_shadow_light"][:count])
        checked |= {"PYSHADE_NUM_SHADOWS", "PYSHADE_SHADOW_LIGHTS"}
    for k in range(count):
        assert int(defines[f"PYSHADE_SHADOW_PCF_{k}"]) == uniforms["u_shadow_pcf"][k]
        assert _glsl_value(defines[f"PYSHADE_SHADOW_CUBE_{k}"]) == uniforms["u_shadow_cube"][k]
        checked |= {f"PYSHADE_SHADOW_PCF_{k}", f"PYSHADE_SHADOW_CUBE_{k}"}
    # Compile-only switches: no uniform to agree with, the feature itself.
    for define, on in (("PYSHADE_WITH_CLIP_PLANE", features.clip_plane),
                       ("PYSHADE_SURFACE_OUTPUTS", features.surface_outputs),
                       ("PYSHADE_OUTPUT_PLAN", bool(features.outputs)),
                       ("PYSHADE_SEPARATE_SPECULAR", features.separate_specular),
                       ("PYSHADE_GL21_FLAT", features.gl21 and features.shading == "flat")):
        assert (define in defines) == on, define
        checked.add(define)
    for location, name in enumerate(features.outputs, start=1):
        assert int(defines[f"PYSHADE_OUT_{name.upper()}"]) == location
        checked.add(f"PYSHADE_OUT_{name.upper()}")
    assert set(defines) <= checked, f"defines no rule checked: {set(defines) - checked}"


def test_a_switch_named_after_a_field_follows_it() -> None:
    """PYSHADE_WITH_FRESNEL is true (or present) exactly where ``fresnel`` is, and so on
    for every define named after a bool field (VERTEX_COLOR after vertex_colors)."""
    bools = {f.name for f in fields(ShaderFeatures) if isinstance(f.default, bool)}
    followed = set()
    for features in SAMPLE:
        for define, value in _defines(features).items():
            stem = define.removeprefix("PYSHADE_WITH_").lower()
            field = next((n for n in (stem, stem + "s") if n in bools), None)
            if define.startswith("PYSHADE_WITH_") and field:
                assert (value or "true") == ("true" if getattr(features, field) else "false"), \
                    (define, features)
                followed.add(define)
    assert len(followed) >= 12  # the naming holds for most switches


def test_the_uber_programs_ids_are_the_glsl_constants() -> None:
    shading = glsl.int_constants(glsl.code("interface/shading_models.glsl"), "SHADING")
    alpha = glsl.int_constants(glsl.code("texture/alpha_test.glsl"), "ALPHA")
    for features in SAMPLE:
        uniforms = dict(uber_uniforms(features, 1))
        # Lit wireframe edges are the Phong program drawn in line mode.
        drawn = "phong" if features.shading == "wireframe" and features.lit_edges \
            else features.shading
        assert uniforms["u_shading"] == shading[drawn]
        assert uniforms["u_alpha_mode"] == alpha[features.alpha_mode]
        assert _defines(features).get("PYSHADE_ALPHA_MODE", "0") == str(alpha[features.alpha_mode])


def test_defines_keep_their_order() -> None:
    """The order is part of each variant's text; written out for a few variants."""
    busy = ShaderFeatures(
        light_types=("directional", "point"), specular_model="phong", shadows=((1, 3, True),),
        texture=True, textured_specular=True, emission_texture=True, vertex_colors=True,
        alpha_mode="mask", clip_plane=True).with_outputs(("position", "depth"))
    assert busy.defines() == (
        "PYSHADE_NUM_LIGHTS 2", "PYSHADE_LIGHT_TYPE(j, light) int[2](0, 1)[j]",
        "PYSHADE_WITH_ATTENUATION true", "PYSHADE_WITH_SPECULAR_PHONG true",
        "PYSHADE_WITH_UNGATED_SPECULAR false", "PYSHADE_WITH_FRESNEL false",
        "PYSHADE_WITH_TWO_SIDED false", "PYSHADE_WITH_INFINITE_VIEWER false",
        "PYSHADE_NUM_SHADOWS 1", "PYSHADE_SHADOW_LIGHTS int[1](1)",
        "PYSHADE_SHADOW_PCF_0 3", "PYSHADE_SHADOW_CUBE_0 true", "PYSHADE_WITH_CLIP_PLANE",
        "PYSHADE_WITH_TEXTURE", "PYSHADE_WITH_MIRRORED_REPEAT false",
        "PYSHADE_WITH_TEXTURED_SPECULAR true", "PYSHADE_WITH_UV",
        "PYSHADE_WITH_EMISSION_TEXTURE", "PYSHADE_WITH_VERTEX_COLOR", "PYSHADE_ALPHA_MODE 1",
        "PYSHADE_SURFACE_OUTPUTS", "PYSHADE_OUTPUT_PLAN", "PYSHADE_OUT_POSITION 1",
        "PYSHADE_OUT_DEPTH 2")
    mirror = ShaderFeatures(mirror=True, reflect_fresnel=True, unlit=True, opacity_texture=True,
                            infinite_viewer=True, gated_specular=False)
    assert mirror.defines()[2:] == (
        "PYSHADE_WITH_ATTENUATION true", "PYSHADE_WITH_SPECULAR_PHONG false",
        "PYSHADE_WITH_UNGATED_SPECULAR true", "PYSHADE_WITH_FRESNEL false",
        "PYSHADE_WITH_TWO_SIDED false", "PYSHADE_WITH_INFINITE_VIEWER true",
        "PYSHADE_WITH_MIRROR", "PYSHADE_WITH_REFLECT_FRESNEL true", "PYSHADE_WITH_UV",
        "PYSHADE_WITH_OPACITY_TEXTURE", "PYSHADE_WITH_UNLIT true")
    gl21 = ShaderFeatures(shading="flat", gl21=True, separate_specular=True, light_types=())
    assert gl21.defines()[-2:] == ("PYSHADE_SEPARATE_SPECULAR", "PYSHADE_GL21_FLAT")
    uber = ShaderFeatures.uber_program(surface_outputs=True).with_outputs(("mask",))
    assert uber.defines() == ("PYSHADE_UBER", "PYSHADE_NUM_LIGHTS 8", "PYSHADE_SURFACE_OUTPUTS",
                              "PYSHADE_OUTPUT_PLAN", "PYSHADE_OUT_MASK 1")


def test_features_glsl_names_only_switches_of_the_table() -> None:
    table_names = {name for row in SWITCHES for name in row.glsl}
    table_uniforms = {name for row in SWITCHES for name in row.uniform_names}
    tested = glsl.tested_names(FEATURES_GLSL) - {"PYSHADE_FEATURES"}  # its include guard
    assert tested <= table_names, f"features.glsl tests {tested - table_names}, no row's name"
    declared = glsl.uniforms(FEATURES_GLSL)
    assert declared == table_uniforms, (
        f"declared in features.glsl only: {declared - table_uniforms}; "
        f"table uniforms features.glsl does not declare: {table_uniforms - declared}")
    assert glsl.uniforms(glsl.uber_block(FEATURES_GLSL)) == declared  # the uber program's


def test_features_glsl_documents_names_that_exist() -> None:
    """Its header comment lists switches and uniforms: each is the table's."""
    text = (shader_root() / "interface" / "features.glsl").read_text()
    header = text[:text.index("*/")]
    table = {name for row in SWITCHES for name in (*row.glsl, *row.uniform_names)}
    named = glsl.pyshade_names(header) | set(re.findall(r"\bu_\w+", header))
    assert named and named <= table, f"documented but no row's: {named - table}"


def test_every_row_is_read_by_the_shaders() -> None:
    """A row's names are read in features.glsl, or in the files its ``read_in`` names
    (compile-only switches); a row without names chooses a program."""
    in_features = (glsl.tested_names(FEATURES_GLSL) | glsl.defined_names(FEATURES_GLSL)
                   | glsl.pyshade_names(FEATURES_GLSL))
    for row in SWITCHES:
        elsewhere = set().union(*(glsl.pyshade_names(glsl.code(path)) for path in row.read_in))
        unread = [name for name in row.glsl if name not in in_features | elsewhere]
        assert not unread, f"row {row.label!r}: {unread} read neither in features.glsl " \
            f"nor in its read_in files {row.read_in}"
        for path in row.read_in:
            assert set(row.glsl) & glsl.pyshade_names(glsl.code(path)), \
                f"row {row.label!r}: {path} reads none of {row.glsl}"
        if not row.glsl and not row.uniform_names:
            assert set(row.fields) <= PROGRAM_CHOICES, row.label
            chosen = replace(ShaderFeatures(), **{name: True for name in row.fields})
            assert chosen.program != ShaderFeatures().program


def test_the_shaders_read_no_switch_the_table_does_not_write() -> None:
    """Every PYSHADE_* name in the shaders is defined by a shader file (include guards,
    macros, features.glsl's defaults) or written by a row: none is a switch that no
    Python code can turn on."""
    files = glsl.shader_files()
    defined = set().union(*(glsl.defined_names(glsl.code(p)) for p in files))
    table_names = {name for row in SWITCHES for name in row.glsl}
    for path in files:
        strays = glsl.pyshade_names(glsl.code(path)) - defined - table_names
        assert not strays, f"{path.name} reads {strays}: no row of the switch table writes them"
    assert len([n for n in table_names if n.startswith("PYSHADE_SHADOW_PCF_")]) \
        == MAX_SHADOW_LIGHTS


@pytest.mark.parametrize("surface_outputs", [False, True])
def test_the_compiled_uber_program_has_the_table_uniforms(renderer: Renderer,
                                                          surface_outputs: bool) -> None:
    """Each table uniform is active in the linked uber program (or read nowhere, so the
    compiler may drop it), and set_switches writes every one of them."""
    uber = ShaderFeatures.uber_program(surface_outputs)
    program = renderer.program(uber)
    text = "\n".join(glsl.strip_comments(s.text) for s in variant_sources(uber).values())
    features = ShaderFeatures(shading="flat", light_types=("point", "spot"), two_sided=True,
                              shadows=((1, 3, True),), texture=True, alpha_mode="blend",
                              reflection=True, vertex_colors=True, opacity_texture=True)
    with renderer.current():
        set_switches(lambda name, value: set_uniform(program, name, value), features, 2)
        for name, value in uber_uniforms(features, 2):
            member = program.get(name, None)
            if not isinstance(member, moderngl.Uniform):
                uses = len(re.findall(rf"\b{name}\b", text))
                assert uses == 1, f"{name} is read ({uses - 1} times) yet not in the program"
                continue
            expected = list(value) if isinstance(value, tuple) else value
            got = member.value
            if isinstance(expected, list):
                assert [int(v) for v in got] == [int(v) for v in expected], name
            else:
                assert int(got) == int(expected), name


def test_the_report_shows_each_row_away_from_its_default() -> None:
    assert report_features(ShaderFeatures()) == "shading=phong lights=[directional]"
    for features in SAMPLE:
        report = report_features(features)
        for row in SWITCHES:
            changed = any(getattr(features, name) != getattr(ShaderFeatures(), name)
                          for name in row.fields)
            assert (f" {row.label}=" in f" {report}") == (changed or row.always_reported), \
                (row.label, report)
