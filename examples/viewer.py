"""The embedding example: pyshade's shaders inside a host app's own window and loop.

    .venv/bin/python examples/viewer.py [SCENE.toml] [--size 640x480]

This is not pyshade's viewer (that is ``pyshade view``, which draws every feature with
the same Renderer as a headless render). It shows how a host app that owns its window,
context, buffers and draw loop (here glfw + moderngl) uses pyshade: it asks
``pyshade.gpu.embedding.shader_source`` for a variant's GLSL, compiles it, fills the three
std140 uniform blocks (lights, material, frame) with ``pyshade.gpu.std140`` and draws its own
vertex buffers.

What it draws: every light type (directional, point, spot, ambient) with attenuation,
plastic and metal materials, Phong and Blinn specular, gated or ungated specular, a local
or infinite viewer, two-sided lighting, achromatic scenes, the wireframe, flat, Gouraud
and Phong shading models (hidden-line wireframes included) and OpenGL 2.1 compatibility
lighting; the same pixels as the headless render for scenes made of those.
What it does not draw: textures, shadow maps, environment reflections, the planar mirror,
vertex colours, transparency, emission / specular / opacity maps, MSAA and sRGB output
encoding. Each needs host-side work (texture units, extra passes,
render targets) that ``pyshade.render.Renderer`` does and this example leaves out to stay
short; when the loaded scene uses any of them it prints a warning naming them, and draws
those objects with their plain material.

Drag with the left mouse button to orbit, scroll to zoom. Keys: 1 wireframe, 2 flat,
3 Gouraud, 4 Phong; M next material from the classic table; B Blinn <-> Phong specular;
Esc quits. ``--frames N --screenshot out.png`` draws N frames, saves the window's pixels
and exits (the test suite does that under Xvfb).
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import replace
from pathlib import Path

import glfw
import moderngl
import numpy as np

from pyshade.gpu import std140 as blocks
from pyshade.gpu.embedding import shader_source
from pyshade.plan import features_for
from pyshade.render import save_png
from pyshade.scene import Scene, load_scene
from pyshade.scene.named_materials import MATERIAL_NAMES, named_material

# The features features_for may switch on that this example does not draw.
UNDRAWN = {"texture": False, "texture_mirrored_repeat": False, "textured_specular": False,
           "shadows": (), "reflection": False, "mirror": False, "vertex_colors": False,
           "alpha_mode": "opaque", "emission_texture": False, "specular_texture": False,
           "opacity_texture": False}


def undrawn_features(scene: Scene) -> list[str]:
    """What the scene uses that this example leaves out, each with where it is used."""
    def names(objects: list[object]) -> str:
        return ", ".join(o.name for o in objects)  # type: ignore[attr-defined]

    found = []
    textured = [o for o in scene.objects if o.material.texture is not None]
    if textured:
        found.append(f"textures (on {names(textured)})")
    casting = [str(i + 1) for i, light in enumerate(scene.lights) if light.casts_shadows]
    if casting:
        found.append(f"shadow maps (of light {', '.join(casting)})")
    mirrors = [o for o in scene.objects if o.material.mirror and o.material.reflectivity > 0]
    if mirrors:
        found.append(f"the planar mirror (on {names(mirrors)})")
    reflecting = [o for o in scene.objects
                  if o.material.reflectivity > 0 and not o.material.mirror]
    if reflecting and scene.environment is not None:
        found.append(f"environment reflections (on {names(reflecting)})")
    coloured = [o for o in scene.objects if o.mesh.colors is not None]
    if coloured:
        found.append(f"vertex colours (on {names(coloured)})")
    see_through = [o for o in scene.objects if o.material.alpha_mode != "opaque"]
    if see_through:
        found.append(f"transparency (on {names(see_through)})")
    mapped = [o for o in scene.objects if any(
        t is not None for t in (o.material.emission_texture, o.material.specular_texture,
                                o.material.opacity_texture))]
    if mapped:
        found.append(f"emission, specular and opacity maps (on {names(mapped)})")
    if scene.output_encoding != "linear":
        found.append(f"{scene.output_encoding} output encoding")
    return found


SHADING_KEYS = {glfw.KEY_1: "wireframe", glfw.KEY_2: "flat", glfw.KEY_3: "gouraud",
                glfw.KEY_4: "phong"}


class Viewer:
    """One window, one scene; programs compiled per variant as the user switches."""

    def __init__(self, scene: Scene, size: tuple[int, int]) -> None:
        if not glfw.init():
            raise SystemExit("glfw could not initialise (no display? set DISPLAY or use Xvfb)")
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
        glfw.window_hint(glfw.RESIZABLE, False)
        self.window = glfw.create_window(size[0], size[1], "pyshade viewer", None, None)
        if not self.window:
            glfw.terminate()
            raise SystemExit("glfw could not open an OpenGL 3.3 core window")
        glfw.make_context_current(self.window)
        self.ctx = moderngl.create_context(require=330)
        self.scene = scene.with_size(size)
        self.size = size
        self.programs: dict[object, moderngl.Program] = {}
        self.buffers: dict[str, moderngl.Buffer] = {}
        self.meshes: dict[str, tuple[moderngl.Buffer, moderngl.Buffer]] = {}
        self.material_index = -1
        eye = np.subtract(scene.camera.eye, scene.camera.target)
        self.distance = float(np.linalg.norm(eye))
        self.yaw = math.atan2(eye[0], eye[2])
        self.pitch = math.asin(eye[1] / self.distance)
        self.dragging: tuple[float, float] | None = None
        glfw.set_key_callback(self.window, self.on_key)
        glfw.set_mouse_button_callback(self.window, self.on_button)
        glfw.set_cursor_pos_callback(self.window, self.on_move)
        glfw.set_scroll_callback(self.window, self.on_scroll)

    # ---------------------------------------------------------------- input
    def on_key(self, window: object, key: int, code: int, action: int, mods: int) -> None:
        if action != glfw.PRESS:
            return
        if key == glfw.KEY_ESCAPE:
            glfw.set_window_should_close(self.window, True)
        elif key in SHADING_KEYS:
            self.scene = replace(self.scene, objects=tuple(
                replace(o, shading=SHADING_KEYS[key]) for o in self.scene.objects))
        elif key == glfw.KEY_M:
            self.material_index = (self.material_index + 1) % len(MATERIAL_NAMES)
            material = named_material(MATERIAL_NAMES[self.material_index])
            self.scene = replace(self.scene, objects=tuple(
                replace(o, material=replace(material, specular_model=o.material.specular_model))
                for o in self.scene.objects))
            title = f"pyshade viewer: {MATERIAL_NAMES[self.material_index]}"
            glfw.set_window_title(self.window, title)
        elif key == glfw.KEY_B:
            self.scene = replace(self.scene, objects=tuple(replace(o, material=replace(
                o.material, specular_model="phong" if o.material.specular_model == "blinn"
                else "blinn")) for o in self.scene.objects))

    def on_button(self, window: object, button: int, action: int, mods: int) -> None:
        if button == glfw.MOUSE_BUTTON_LEFT:
            self.dragging = glfw.get_cursor_pos(self.window) if action == glfw.PRESS else None

    def on_move(self, window: object, x: float, y: float) -> None:
        if self.dragging is None:
            return
        dx, dy = x - self.dragging[0], y - self.dragging[1]
        self.dragging = (x, y)
        self.yaw -= dx * 0.01
        self.pitch = max(-1.5, min(1.5, self.pitch + dy * 0.01))

    def on_scroll(self, window: object, dx: float, dy: float) -> None:
        self.distance = max(0.2, self.distance * (0.9 ** dy))

    # ---------------------------------------------------------------- drawing
    def camera_scene(self) -> Scene:
        target = np.asarray(self.scene.camera.target, float)
        offset = self.distance * np.array([math.cos(self.pitch) * math.sin(self.yaw),
                                           math.sin(self.pitch),
                                           math.cos(self.pitch) * math.cos(self.yaw)])
        camera = replace(self.scene.camera, eye=tuple(target + offset))  # type: ignore[arg-type]
        return replace(self.scene, camera=camera)

    def program(self, features: object) -> moderngl.Program:
        if features not in self.programs:
            source = shader_source(features)  # type: ignore[arg-type]
            program = self.ctx.program(**source.program_kwargs())
            for name, binding in source.blocks.items():
                block = program.get(name, None)
                if isinstance(block, moderngl.UniformBlock):
                    block.binding = binding
            self.programs[features] = program
        return self.programs[features]

    def block(self, name: str, data: bytes) -> None:
        buffer = self.buffers.get(name)
        if buffer is None or buffer.size < len(data):
            buffer = self.ctx.buffer(reserve=max(len(data), 256), dynamic=True)
            self.buffers[name] = buffer
        buffer.write(data)
        buffer.bind_to_uniform_block(blocks.BINDINGS[name])

    def draw(self) -> None:
        scene = self.camera_scene().prepared()
        camera = scene.camera
        self.ctx.screen.use()
        self.ctx.viewport = (0, 0, *self.size)
        self.ctx.clear(*scene.background, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST)
        view_projection = camera.projection_matrix(self.size) @ camera.view_matrix()
        lights = scene.directed_lights()
        self.block("PyshadeLights", blocks.pack_lights(
            lights, max(len(lights), 1), view_direction=camera.view_direction()))
        self.block("PyshadeFrame", blocks.pack_frame(camera.eye, camera.view_direction(),
                                                     scene.total_global_ambient()))
        for index, obj in enumerate(scene.objects):
            features = replace(features_for(scene, obj, "main"), **UNDRAWN)
            program = self.program(features)
            model = obj.model_matrix()  # the transform with the mesh's origin (far meshes)
            uniforms = {
                "u_model": model, "u_view_projection": view_projection,
                "u_normal_matrix": np.linalg.inv(model[:3, :3]).T,
            }
            for name, matrix in uniforms.items():
                if name in program:
                    program[name].write(np.ascontiguousarray(matrix.T, np.float32).tobytes())
            values = {"u_alpha": 1.0, "u_object_id": index,
                      "u_winding_sign": float(np.sign(np.linalg.det(model[:3, :3]))),
                      "u_edge_color": tuple(obj.wire_color)}
            for name, value in values.items():
                if name in program:
                    program[name].value = value
            self.block("PyshadeMaterial", blocks.pack_material(obj.material))
            vao = self.vertex_array(program, obj.mesh)
            if obj.shading == "wireframe" and not obj.lit_edges:
                screen = self.ctx.screen  # hidden lines: depth-only fill, then the edges
                screen.color_mask = (False,) * 4
                screen.use()
                self.ctx.polygon_offset = (1.0, 1.0)
                vao.render(moderngl.TRIANGLES)
                self.ctx.polygon_offset = (0.0, 0.0)
                screen.color_mask = (True,) * 4
                screen.use()
                self.ctx.wireframe, self.ctx.depth_func = True, "<="
                vao.render(moderngl.TRIANGLES)
                self.ctx.wireframe, self.ctx.depth_func = False, "<"
            else:
                vao.render(moderngl.TRIANGLES)
            vao.release()

    def vertex_array(self, program: moderngl.Program, mesh: object) -> moderngl.VertexArray:
        key = mesh.key  # type: ignore[attr-defined]
        if key not in self.meshes:
            data = np.hstack([mesh.positions, mesh.normals]).astype(np.float32)  # type: ignore[attr-defined]
            self.meshes[key] = (self.ctx.buffer(data.tobytes()),
                                self.ctx.buffer(mesh.faces.tobytes()))  # type: ignore[attr-defined]
        vbo, ibo = self.meshes[key]
        layout = (vbo, "3f 3f", "in_position", "in_normal") if "in_normal" in program else (
            vbo, "3f 3x4", "in_position")
        return self.ctx.vertex_array(program, [layout], index_buffer=ibo, index_element_size=4)

    def screenshot(self) -> np.ndarray:
        raw = self.ctx.screen.read(components=4, alignment=1)
        return np.flipud(np.frombuffer(raw, np.uint8).reshape(self.size[1], self.size[0], 4))

    def run(self, frames: int | None, screenshot: Path | None) -> None:
        drawn = 0
        while not glfw.window_should_close(self.window):
            self.draw()
            drawn += 1
            if screenshot is not None and frames is not None and drawn >= frames:
                self.ctx.finish()
                save_png(self.screenshot(), screenshot)
                break
            glfw.swap_buffers(self.window)
            glfw.poll_events()
            if frames is not None and drawn >= frames:
                break
        glfw.terminate()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    default = Path(__file__).resolve().parent.parent / "scenes" / "materials.toml"
    parser.add_argument("scene", nargs="?", type=Path, default=default)
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--frames", type=int, default=None)
    parser.add_argument("--screenshot", type=Path, default=None)
    args = parser.parse_args(argv)
    size = tuple(int(v) for v in args.size.lower().split("x"))
    scene = load_scene(args.scene)
    missing = undrawn_features(scene)
    if missing:
        print(f"warning: {args.scene.name} uses what this embedding example does not draw: "
              f"{'; '.join(missing)}. It draws the scene without them (plain materials, no "
              f"shadows, no reflections); `pyshade view {args.scene}` draws everything.",
              file=sys.stderr)
    Viewer(scene, size).run(args.frames, args.screenshot)  # type: ignore[arg-type]
    return 0


if __name__ == "__main__":
    sys.exit(main())
