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

from ..conftest import ROOT, SCENES

# Phong fragment stage's last colour write, and a darker edit of it.
LIT_OUTPUT = "out_color = vec4(color, PYSHADE_ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);"
DARKER_OUTPUT = LIT_OUTPUT.replace("vec4(color,", "vec4(color * 0.5,")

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
        program.write_text(good.replace(LIT_OUTPUT, DARKER_OUTPUT))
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


def test_forget_images_uploads_a_changed_texture_again(renderer: Renderer,
                                                       tmp_path: Path) -> None:
    from PIL import Image

    image = tmp_path / "tex.png"
    Image.new("RGBA", (2, 2), (200, 20, 20, 255)).save(image)
    path = tmp_path / "scene.toml"
    path.write_text('[camera]\neye = [0, 0, 2.5]\n[[lights]]\ntype = "directional"\n'
                    'direction = [0, 0, 1]\n[[objects]]\nmesh = "plane"\n'
                    'transform = { rotate = [90, 0, 0] }\n[objects.material]\n'
                    'specular = 0.0\ntexture = { image = "tex.png", filter = "nearest" }\n')
    centre = (SIZE[1] // 2, SIZE[0] // 2)
    red = renderer.render(load_scene(path), size=SIZE).color[centre]
    Image.new("RGBA", (2, 2), (20, 20, 200, 255)).save(image)
    stale = renderer.render(load_scene(path), size=SIZE).color[centre]
    renderer.forget_images()
    blue = renderer.render(load_scene(path), size=SIZE).color[centre]
    assert red[0] > red[2] and (stale == red).all()  # the GPU copy outlived the file
    assert blue[2] > blue[0]
