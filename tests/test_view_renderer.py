"""What the window needs from the Renderer, headless: compiling from another GLSL folder,
recompiling all or nothing, and the drawn framebuffer a host copies into its window."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from pyshade.errors import ShaderCompileError
from pyshade.render import Renderer
from pyshade.scene import load_scene

from .conftest import ROOT, SCENES

SIZE = (48, 48)


def test_reload_shaders_recompiles_all_or_nothing(backend: str, tmp_path: Path) -> None:
    shaders = tmp_path / "shaders"
    shutil.copytree(ROOT / "shaders", shaders)
    program = shaders / "programs" / "phong_shading.frag"
    good = program.read_text()
    scene = load_scene(SCENES / "single_directional.toml")
    renderer = Renderer(backend, shader_root=shaders)
    try:
        before = renderer.render(scene, size=SIZE, dtype="float32").color
        program.write_text(good.replace("out_color = vec4(color, u_alpha);",
                                        "out_color = vec4(color * 0.5, u_alpha);"))
        assert renderer.reload_shaders() == 1
        darker = renderer.render(scene, size=SIZE, dtype="float32").color
        np.testing.assert_allclose(darker[..., :3], before[..., :3] * 0.5, atol=1e-6)
        assert before[..., :3].max() > 0.5
        lines = good.splitlines(keepends=True)
        main = next(i for i, line in enumerate(lines, 1) if line.startswith("void main()"))
        program.write_text("".join([*lines[:main], "    undeclared_name = 1.0;\n",
                                    *lines[main:]]))
        with pytest.raises(ShaderCompileError, match=rf"programs/phong_shading\.frag:{main + 1}:"):
            renderer.reload_shaders()
        # The failed reload left the last good program drawing.
        np.testing.assert_array_equal(renderer.render(scene, size=SIZE, dtype="float32").color,
                                      darker)
    finally:
        renderer.release()


def test_drawn_framebuffer_holds_the_render(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "mirror.toml")
    for samples in (0, 4):
        expected = renderer.render(scene, size=SIZE, samples=samples).color
        renderer.draw(scene, size=SIZE, samples=samples)
        with renderer.current():
            framebuffer = renderer.drawn_framebuffer(size=SIZE, samples=samples)
            assert framebuffer.samples == 0
            raw = framebuffer.read(components=4)
        image = np.flipud(np.frombuffer(raw, np.uint8).reshape(SIZE[1], SIZE[0], 4))
        np.testing.assert_array_equal(image, expected)
