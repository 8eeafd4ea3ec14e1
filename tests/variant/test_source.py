"""The include resolver, variant defines, and compile errors named in the original files."""

from __future__ import annotations

from pathlib import Path

import pytest

from pyshade.errors import ShaderCompileError
from pyshade.render import Renderer
from pyshade.variant.source import ShaderFeatures, assemble, compile_program, shader_root


def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return tmp_path


def test_includes_are_resolved_once_with_line_origins(tmp_path: Path) -> None:
    root = _tree(tmp_path, {
        "lib/a.glsl": "float a() { return 1.0; }\n",
        "lib/b.glsl": '#include "lib/a.glsl"\nfloat b() { return a(); }\n',
        "programs/p.frag": '#include "lib/a.glsl"\n#include "lib/b.glsl"\nvoid main() {}\n',
    })
    source = assemble("programs/p.frag", ("X 1",), root)
    lines = source.text.splitlines()
    assert lines[0] == "#version 330 core" and lines[1] == "#define X 1"
    assert source.text.count("float a()") == 1
    assert source.origin(lines.index("float b() { return a(); }") + 1) == ("lib/b.glsl", 2)
    assert source.origin(lines.index("void main() {}") + 1) == ("programs/p.frag", 3)


def test_an_include_first_pasted_inside_a_conditional_is_pasted_again(tmp_path: Path) -> None:
    # The first include sits in a block the preprocessor drops; the second must still
    # bring the function (its guard makes the second copy inert when both are live).
    guarded = "#ifndef LIB_W\n#define LIB_W\nfloat w() { return 2.0; }\n#endif\n"
    root = _tree(tmp_path, {
        "lib/w.glsl": guarded,
        "lib/x.glsl": '#include "lib/w.glsl"\nfloat x() { return w(); }\n',
        "programs/p.frag": '#ifdef OFF\n#include "lib/w.glsl"\n#endif\n#include "lib/x.glsl"\n'
                           '#include "lib/w.glsl"\nvoid main() {}\n',
    })
    text = assemble("programs/p.frag", (), root).text
    assert text.count("float w()") == 2  # once inside #ifdef OFF, once for lib/x.glsl
    assert text.index("float x()") > text.rindex("float w()")


def test_include_cycle_and_missing_file_are_reported(tmp_path: Path) -> None:
    root = _tree(tmp_path, {"x.glsl": '#include "y.glsl"\n', "y.glsl": '#include "x.glsl"\n',
                            "z.glsl": '#include "gone.glsl"\n'})
    with pytest.raises(ShaderCompileError, match=r"cycle: x.glsl -> y.glsl -> x.glsl"):
        assemble("x.glsl", (), root)
    with pytest.raises(ShaderCompileError, match=r"'gone.glsl' not found.*included from z.glsl"):
        assemble("z.glsl", (), root)


def test_compile_error_names_the_included_file_and_line(renderer: Renderer,
                                                        tmp_path: Path) -> None:
    root = _tree(tmp_path, {
        "lib/good.glsl": "float good() { return 1.0; }\n",
        "lib/broken.glsl": "// a comment line\nfloat broken() {\n    return undefined_name;\n}\n",
        "programs/p.vert": "void main() { gl_Position = vec4(0.0); }\n",
        "programs/p.frag": ('#include "lib/good.glsl"\n#include "lib/broken.glsl"\n'
                            "out vec4 color;\nvoid main() { color = vec4(broken()); }\n"),
    })
    vertex = assemble("programs/p.vert", (), root)
    fragment = assemble("programs/p.frag", (), root)
    with renderer.current(), pytest.raises(ShaderCompileError) as info:
        compile_program(renderer.ctx, {"vertex_shader": vertex, "fragment_shader": fragment})
    assert "lib/broken.glsl:3:" in str(info.value)
    assert "undefined_name" in str(info.value)


@pytest.mark.parametrize("features", [
    ShaderFeatures(),
    ShaderFeatures(light_types=("directional", "point", "spot") * 3, specular_model="phong",
                   infinite_viewer=True, two_sided=True, gated_specular=False, fresnel=True,
                   surface_outputs=True),
    ShaderFeatures(shading="flat", light_types=()),
    ShaderFeatures(gl21=True, separate_specular=True, two_sided=True),
    ShaderFeatures.uber_program(),
    ShaderFeatures.uber_program(surface_outputs=True),
])
def test_chosen_variants_and_the_uber_programs_compile_and_are_cached(
        renderer: Renderer, features: ShaderFeatures) -> None:
    program = renderer.program(features)
    assert program is renderer.program(features)  # cached


def test_defines_follow_features() -> None:
    dark = ShaderFeatures(light_types=()).defines()
    assert dark[:2] == ("PYSHADE_NUM_LIGHTS 1", "PYSHADE_LIGHT_TYPE(j, light) int[1](0)[j]")
    defines = ShaderFeatures(light_types=("point", "spot", "directional"),
                             specular_model="phong", two_sided=True).defines()
    assert "PYSHADE_NUM_LIGHTS 3" in defines
    assert "PYSHADE_LIGHT_TYPE(j, light) int[3](1, 2, 0)[j]" in defines
    assert "PYSHADE_WITH_SPECULAR_PHONG true" in defines
    assert "PYSHADE_WITH_TWO_SIDED true" in defines
    assert "PYSHADE_WITH_FRESNEL false" in defines
    uber = ShaderFeatures.uber_program().defines()
    assert uber == ("PYSHADE_UBER", "PYSHADE_NUM_LIGHTS 8")


def test_every_library_file_has_an_include_guard_and_header() -> None:
    guards = set()
    paths = [p for folder in ("interface", "math", "lighting", "shadow", "texture", "reflection",
                              "raster")
             for p in sorted((shader_root() / folder).glob("*.glsl"))]
    paths.append(shader_root() / "outputs" / "encode_srgb.glsl")
    for path in paths:
        text = path.read_text()
        assert text.startswith("/*"), f"{path.name}: start with a header comment"
        guard = f"PYSHADE_{path.stem.upper()}"
        assert f"#ifndef {guard}\n#define {guard}" in text, f"{path.name}: include guard"
        guards.add(guard)
    # A feature switch named like a guard would silently drop that file.
    every = ShaderFeatures(light_types=("point",), fresnel=True, two_sided=True,
                           separate_specular=True, surface_outputs=True)
    switches = {d.split()[0].split("(")[0] for d in (*every.defines(), "PYSHADE_UBER")}
    assert not switches & guards
