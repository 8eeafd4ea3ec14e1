"""Embedding: the std140 layout against the driver, shader_source in a host program, and
the example viewer in a real window (Xvfb) against the headless render."""

from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import moderngl
import numpy as np
import pytest
from PIL import Image

from pyshade.gpu import context
from pyshade.gpu import std140 as blocks
from pyshade.gpu.embedding import ATTRIBUTES, UNIFORMS, shader_source
from pyshade.plan import features_for
from pyshade.render import Renderer, get_renderer
from pyshade.scene import load_scene
from pyshade.variant.source import ShaderFeatures

from ..conftest import ROOT, SCENES

GL_UNIFORM_OFFSET = 0x8A3B
GL_UNIFORM_ARRAY_STRIDE = 0x8A3C
GL_INVALID_INDEX = 0xFFFFFFFF


def _driver_offsets(renderer: Renderer, program: moderngl.Program,
                    names: list[str]) -> dict[str, tuple[int, int]]:
    """(offset, array stride) of each uniform block member, as the GL driver lays it out."""
    address = context.gl_function_address(renderer.backend, "glGetUniformIndices")  # type: ignore[arg-type]
    get_indices = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_int,
                                   ctypes.POINTER(ctypes.c_char_p),
                                   ctypes.POINTER(ctypes.c_uint))(address)
    address = context.gl_function_address(renderer.backend, "glGetActiveUniformsiv")  # type: ignore[arg-type]
    get_params = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_int,
                                  ctypes.POINTER(ctypes.c_uint), ctypes.c_uint,
                                  ctypes.POINTER(ctypes.c_int))(address)
    count = len(names)
    c_names = (ctypes.c_char_p * count)(*[n.encode() for n in names])
    indices = (ctypes.c_uint * count)()
    offsets = (ctypes.c_int * count)()
    strides = (ctypes.c_int * count)()
    with renderer.current():
        get_indices(program.glo, count, c_names, indices)
        assert all(i != GL_INVALID_INDEX for i in indices), list(indices)
        get_params(program.glo, count, indices, GL_UNIFORM_OFFSET, offsets)
        get_params(program.glo, count, indices, GL_UNIFORM_ARRAY_STRIDE, strides)
    return {n: (offsets[i], strides[i]) for i, n in enumerate(names)}


def test_packing_matches_the_drivers_std140_offsets(renderer: Renderer) -> None:
    features = ShaderFeatures(light_types=("directional", "point", "spot"))
    program = renderer.program(features)
    lights = [f"u_lights[0].{name}" for name in blocks.LIGHT_DTYPE.names]
    materials = [f"u_material.{name}" for name in blocks.MATERIAL_DTYPE.names]
    frame = [f"u_{name}" for name in blocks.FRAME_DTYPE.names]
    found = _driver_offsets(renderer, program, [*lights, "u_lights[1].position", *materials,
                                                *frame])
    for name in blocks.LIGHT_DTYPE.names:
        assert found[f"u_lights[0].{name}"][0] == blocks.LIGHT_DTYPE.fields[name][1], name
    assert found["u_lights[1].position"][0] == blocks.LIGHT_DTYPE.itemsize  # the stride
    for name in blocks.MATERIAL_DTYPE.names:
        assert found[f"u_material.{name}"][0] == blocks.MATERIAL_DTYPE.fields[name][1], name
    for name in blocks.FRAME_DTYPE.names:
        assert found[f"u_{name}"][0] == blocks.FRAME_DTYPE.fields[name][1], name
    assert program["PyshadeLights"].size == 3 * blocks.LIGHT_DTYPE.itemsize
    assert program["PyshadeMaterial"].size == blocks.MATERIAL_DTYPE.itemsize
    assert program["PyshadeFrame"].size >= 44


def test_a_host_program_from_shader_source_draws_the_same_pixels(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "materials.toml").prepared()
    size = scene.camera.size
    expected = renderer.render(scene).color
    ctx = renderer.ctx
    with renderer.current():
        framebuffer = ctx.simple_framebuffer(size)
        framebuffer.use()
        framebuffer.clear(*scene.background, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        camera = scene.camera
        lights = scene.directed_lights()
        resources: list[moderngl.Buffer | moderngl.Program | moderngl.VertexArray] = []
        ubos = {name: ctx.buffer(reserve=1024, dynamic=True) for name in blocks.BINDINGS}
        resources += ubos.values()
        ubos["PyshadeLights"].write(blocks.pack_lights(
            lights, view_direction=camera.view_direction()))
        ubos["PyshadeFrame"].write(blocks.pack_frame(camera.eye, camera.view_direction(),
                                                     scene.total_global_ambient()))
        view_projection = camera.projection_matrix() @ camera.view_matrix()
        for obj in scene.objects:
            source = shader_source(features_for(scene, obj, "main"))
            assert set(source.attributes) == set(ATTRIBUTES)
            program = ctx.program(**source.program_kwargs())
            resources.append(program)
            for name, binding in source.blocks.items():
                program[name].binding = binding
                ubos[name].bind_to_uniform_block(binding)
            ubos["PyshadeMaterial"].write(blocks.pack_material(obj.material))
            model = obj.transform.matrix()
            for name, matrix in (("u_model", model), ("u_view_projection", view_projection),
                                 ("u_normal_matrix", np.linalg.inv(model[:3, :3]).T)):
                assert name in UNIFORMS
                program[name].write(np.ascontiguousarray(matrix.T, np.float32).tobytes())
            if "u_alpha" in program:  # only variants that mask or blend read the opacity
                program["u_alpha"].value = obj.material.opacity
            data = np.hstack([obj.mesh.positions, obj.mesh.normals]).astype(np.float32)
            vbo, ibo = ctx.buffer(data.tobytes()), ctx.buffer(obj.mesh.faces.tobytes())
            vao = ctx.vertex_array(program, [(vbo, "3f 3f", "in_position", "in_normal")],
                                   index_buffer=ibo, index_element_size=4)
            resources += [vbo, ibo, vao]
            vao.render(moderngl.TRIANGLES)
        raw = framebuffer.read(components=4)
        image = np.flipud(np.frombuffer(raw, np.uint8).reshape(size[1], size[0], 4))
        framebuffer.release()
        for resource in reversed(resources):
            resource.release()
    np.testing.assert_array_equal(image, expected)


@pytest.mark.parametrize("name", ["materials", "showcase"])
def test_viewer_window_matches_the_headless_render(display: str, tmp_path: Path,
                                                   name: str) -> None:
    shot = tmp_path / "window.png"
    environment = {**os.environ, "DISPLAY": display}
    result = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "viewer.py"), str(SCENES / f"{name}.toml"),
         "--size", "160x120", "--frames", "3", "--screenshot", str(shot)],
        env=environment, capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 0, result.stderr[-2000:]
    assert "warning" not in result.stderr  # it draws everything these scenes use
    window = np.asarray(Image.open(shot)).astype(int)
    headless = get_renderer().render(load_scene(SCENES / f"{name}.toml").with_size(
        (160, 120))).color.astype(int)
    # Both are Mesa llvmpipe (GLX in the window, EGL headless): the same pixels.
    assert np.abs(window[..., :3] - headless[..., :3]).max() <= 1


def test_viewer_example_names_what_it_does_not_draw(display: str, tmp_path: Path) -> None:
    shot = tmp_path / "window.png"
    result = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "viewer.py"), str(SCENES / "textured.toml"),
         "--size", "96x72", "--frames", "1", "--screenshot", str(shot)],
        env={**os.environ, "DISPLAY": display}, capture_output=True, text=True, timeout=120,
        check=False)
    assert result.returncode == 0, result.stderr[-2000:]
    assert "warning: textured.toml uses what this embedding example does not draw: " \
           "textures (on object 0, object 1, object 2, object 3)" in result.stderr
    # ... and draws the scene as it would look without them, not something darker.
    scene = load_scene(SCENES / "textured.toml")
    plain = replace(scene, objects=tuple(replace(o, material=replace(o.material, texture=None))
                                         for o in scene.objects))
    window = np.asarray(Image.open(shot)).astype(int)
    headless = get_renderer().render(plain.with_size((96, 72))).color.astype(int)
    assert np.abs(window[..., :3] - headless[..., :3]).max() <= 1


def test_undrawn_features_names_each_feature_and_where() -> None:
    pytest.importorskip("glfw")  # the example imports it
    sys.path.insert(0, str(ROOT / "examples"))
    try:
        import viewer
    finally:
        sys.path.remove(str(ROOT / "examples"))
    assert viewer.undrawn_features(load_scene(SCENES / "materials.toml")) == []
    assert viewer.undrawn_features(load_scene(SCENES / "shadows.toml")) == [
        "shadow maps (of light 1)"]
    assert viewer.undrawn_features(load_scene(SCENES / "mirror.toml")) == [
        "the planar mirror (on floor)"]
    reflections = viewer.undrawn_features(load_scene(SCENES / "reflections.toml"))
    assert len(reflections) == 1 and reflections[0].startswith("environment reflections")
    srgb = replace(load_scene(SCENES / "materials.toml"), output_encoding="srgb")
    assert viewer.undrawn_features(srgb) == ["srgb output encoding"]
    assert viewer.undrawn_features(load_scene(SCENES / "transparency.toml"))[1:] == [
        "vertex colours (on painted torus)",
        "transparency (on glass sphere, tinted pane, perforated card)",
        "emission, specular and opacity maps (on perforated card)"]
