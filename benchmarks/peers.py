"""pyshade beside Mesa's fixed-function pipeline, pyrender, and a constant-colour floor.

    .venv/bin/pip install -e '.[peers]'     # PyOpenGL and pyrender (optional extra)
    .venv/bin/python benchmarks/peers.py [--frames 30] [--rounds 3] [--markdown F]

Every renderer draws the same geometry (a UV sphere of 8,064 triangles at 256 x 256 and
1024 x 1024, one of 101,888 triangles at 256 x 256; 1, 4 and 8 directional lights) into
an RGBA8 target with a 24-bit depth buffer, and reads the image back, all in one process,
rounds alternating between renderers. Per renderer and scene: median frame time with the
GPU work finished inside the timing, median readback, the sum, resident memory added by
its set-up, and every ratio to pyshade's Gouraud. The floor is the same draw and
readback with a constant-colour fragment shader. Also: import, context and first frame
in a fresh process, and a 1000-frame turntable written to PNGs.

pyrender runs in a child process per scene: its EGL platform code and the other EGL
contexts of this process interfere (GL_INVALID_OPERATION on its own framebuffer), so it
is timed alone, with the same frames, and its readback is inside its frame time.
"""

from __future__ import annotations

import argparse
import ctypes
import importlib.util
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")  # before OpenGL is imported anywhere
os.environ.setdefault("EGL_PLATFORM", "surfaceless")  # no X display for PyOpenGL's EGL

import moderngl
import numpy as np

from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Texture, meshes
from pyshade.scene.meshes import Mesh, with_uvs
from pyshade.scene.texels import texture_texels

ROOT = Path(__file__).resolve().parent.parent
MATERIAL = Material(diffuse=(0.8, 0.5, 0.3), ambient=(0.8, 0.5, 0.3), specular=(0.5, 0.5, 0.5),
                    shininess=32.0)


def _rss() -> int:
    with open("/proc/self/statm") as stream:
        return int(stream.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


@dataclass(frozen=True)
class Case:
    name: str
    mesh: Mesh
    size: tuple[int, int]
    lights: int

    def scene(self, shading: str) -> Scene:
        directions = [(1.0, 1.0, 1.0), (-1.0, 0.5, 1.0), (0.0, -1.0, 1.0), (1.0, -0.5, 0.5),
                      (-0.5, 1.0, 0.2), (0.3, 0.2, 1.0), (-1.0, -1.0, 0.5), (0.8, 0.9, -0.2)]
        k = 1.0 / self.lights
        lights = tuple(Light("directional", direction=d, ambient=(0.1 * k,) * 3,
                             diffuse=(k,) * 3, specular=(k,) * 3)
                       for d in directions[:self.lights])
        camera = Camera(eye=(0.0, 0.0, 3.0), fov_y=45, near=0.5, far=10.0, size=self.size)
        return Scene(camera=camera, lights=lights, objects=(SceneObject(
            self.mesh, MATERIAL, shading=shading),), viewer="infinite")  # type: ignore[arg-type]


class Peer:
    """One renderer under test: set up for a case, then draw (finished) and read back."""

    name = "peer"

    def setup(self, case: Case) -> None: ...
    def draw(self) -> None: ...
    def read(self) -> np.ndarray: ...  # type: ignore[empty-body]
    def close(self) -> None: ...


class Pyshade(Peer):
    def __init__(self, renderer: Renderer, shading: str, cull: bool = True) -> None:
        self.renderer, self.shading, self.cull = renderer, shading, cull
        self.name = f"pyshade {shading}" + ("" if cull else " (every face)")

    def setup(self, case: Case) -> None:
        self.scene = case.scene(self.shading)
        self.size = case.size
        self.draw()

    def draw(self) -> None:
        # pyshade skips a closed mesh's hidden back faces (pyshade.plan.culling); "every face"
        # turns that off, to show what it saves.
        self.renderer.cull_hidden_back_faces = self.cull
        try:
            self.renderer.draw(self.scene)
        finally:
            self.renderer.cull_hidden_back_faces = True

    def read(self) -> np.ndarray:
        return self.renderer.read_back(size=self.size).color


class Floor(Peer):
    """The same geometry, target and readback, with a constant-colour fragment shader."""

    def __init__(self, renderer: Renderer, cull: bool = False) -> None:
        self.renderer, self.cull = renderer, cull
        self.name = "floor (constant colour" + (", back faces culled)" if cull else ")")
        self.objects: list[moderngl.Buffer | moderngl.VertexArray | moderngl.Framebuffer] = []

    def setup(self, case: Case) -> None:
        self.close()
        with self.renderer.current():
            ctx = self.renderer.ctx
            self.program = ctx.program(
                vertex_shader="#version 330 core\nin vec3 in_position;\nuniform mat4 u_mvp;\n"
                              "void main() { gl_Position = u_mvp * vec4(in_position, 1.0); }\n",
                fragment_shader="#version 330 core\nout vec4 color;\n"
                                "void main() { color = vec4(0.8, 0.5, 0.3, 1.0); }\n")
            scene = case.scene("gouraud")
            mvp = scene.camera.projection_matrix() @ scene.camera.view_matrix()
            self.program["u_mvp"].write(np.ascontiguousarray(mvp.T, np.float32).tobytes())
            vbo = ctx.buffer(case.mesh.positions.tobytes())
            ibo = ctx.buffer(case.mesh.faces.tobytes())
            self.vao = ctx.vertex_array(self.program, [(vbo, "3f", "in_position")],
                                        index_buffer=ibo, index_element_size=4)
            self.fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer(case.size)],
                                       depth_attachment=ctx.depth_renderbuffer(case.size))
            self.objects = [vbo, ibo, self.vao, self.fbo]
            self.image = np.empty((case.size[1], case.size[0], 4), np.uint8)

    def draw(self) -> None:
        with self.renderer.current():
            self.fbo.use()
            self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            self.renderer.ctx.enable(moderngl.DEPTH_TEST)
            if self.cull:
                self.renderer.ctx.enable(moderngl.CULL_FACE)
            self.vao.render(moderngl.TRIANGLES)
            self.renderer.ctx.disable(moderngl.CULL_FACE)
            self.renderer.ctx.finish()

    def read(self) -> np.ndarray:
        with self.renderer.current():
            self.fbo.read_into(self.image, components=4)
        return np.flipud(self.image).copy()

    def close(self) -> None:
        with self.renderer.current():
            for thing in self.objects:
                thing.release()
        self.objects = []


class FixedFunction(Peer):
    """Mesa's OpenGL 2.x fixed-function lighting (glLight, glMaterial, VBOs) on an EGL
    compatibility-profile context, through PyOpenGL."""

    def __init__(self, cull: bool = False, texture: Texture | None = None,
                 separate_specular: bool = False, shade_model: str = "smooth") -> None:
        from OpenGL import EGL

        self.cull = cull
        # glShadeModel: GL_SMOOTH, or GL_FLAT for the test of compatibility mode's flat.
        self.shade_model = shade_model
        # For the tests of compatibility mode: GL_MODULATE with this texture, and
        # GL_SEPARATE_SPECULAR_COLOR.
        self.texture, self.separate_specular = texture, separate_specular
        # glEnable(GL_CULL_FACE): what a careful fixed-function user does for a closed mesh.
        self.name = "Mesa fixed function" + (", back faces culled" if cull else "")
        self.EGL = EGL
        # Mesa reads EGL_PLATFORM when the display is opened, not when this module is
        # imported: a caller that restored its environment since then (a test fixture)
        # would otherwise get the X11 platform, and eglInitialize fails without a display.
        os.environ.setdefault("EGL_PLATFORM", "surfaceless")
        display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        major, minor = EGL.EGLint(), EGL.EGLint()
        if not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
            raise RuntimeError("eglInitialize failed")
        config, count = EGL.EGLConfig(), EGL.EGLint()
        attributes = (EGL.EGLint * 5)(EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                                      EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_NONE)
        EGL.eglChooseConfig(display, attributes, ctypes.pointer(config), 1, ctypes.pointer(count))
        EGL.eglBindAPI(EGL.EGL_OPENGL_API)
        # OpenGL 2.1, compatibility profile (EGL_CONTEXT_OPENGL_PROFILE_MASK = COMPAT).
        context = (EGL.EGLint * 7)(0x3098, 2, 0x30FB, 1, 0x30FD, 0x2, EGL.EGL_NONE)
        self.context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, context)
        if not self.context:
            raise RuntimeError("no compatibility-profile EGL context")
        self.display = display
        self.buffers: list[int] = []

    def current(self) -> None:
        EGL = self.EGL
        EGL.eglMakeCurrent(self.display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, self.context)

    def setup(self, case: Case) -> None:
        from OpenGL import GL

        self.current()
        self.close()
        self.case = case
        width, height = case.size
        self.fbo = GL.glGenFramebuffers(1)
        colour, depth = GL.glGenRenderbuffers(2)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, colour)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, width, height)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT24, width, height)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                     GL.GL_RENDERBUFFER, colour)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT,
                                     GL.GL_RENDERBUFFER, depth)
        self.renderbuffers = [colour, depth]
        mesh = case.mesh if self.texture is None else with_uvs(case.mesh)
        columns = [mesh.positions, mesh.normals] + ([] if mesh.uvs is None or self.texture
                                                    is None else [mesh.uvs])
        data = np.hstack(columns).astype(np.float32)
        self.stride = data.shape[1] * 4
        self.texture_name = None
        if self.texture is not None:
            self.texture_name = self._upload(self.texture)
        self.vbo, self.ibo = GL.glGenBuffers(2)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.vbo)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, data.nbytes, data, GL.GL_STATIC_DRAW)
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, self.ibo)
        GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, mesh.faces.nbytes, mesh.faces,
                        GL.GL_STATIC_DRAW)
        self.count = mesh.faces.size
        scene = case.scene("gouraud")
        self.projection = np.ascontiguousarray(scene.camera.projection_matrix().T, np.float32)
        self.view = np.ascontiguousarray(scene.camera.view_matrix().T, np.float32)
        self.lights = scene.lights
        self.image = np.empty((height, width, 4), np.uint8)

    @staticmethod
    def _upload(texture: Texture) -> int:
        """A GL texture of the texture's linear float texels, filtered and wrapped alike."""
        from OpenGL import GL

        texels = np.ascontiguousarray(texture_texels(texture), np.float32)
        name = int(GL.glGenTextures(1))
        GL.glBindTexture(GL.GL_TEXTURE_2D, name)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA32F, texels.shape[1], texels.shape[0], 0,
                        GL.GL_RGBA, GL.GL_FLOAT, texels)
        gl_filter = GL.GL_NEAREST if texture.filter == "nearest" else GL.GL_LINEAR
        wrap = {"repeat": GL.GL_REPEAT, "clamp": GL.GL_CLAMP_TO_EDGE,
                "mirror": GL.GL_MIRRORED_REPEAT}[texture.wrap]
        for parameter, value in ((GL.GL_TEXTURE_MIN_FILTER, gl_filter),
                                 (GL.GL_TEXTURE_MAG_FILTER, gl_filter),
                                 (GL.GL_TEXTURE_WRAP_S, wrap), (GL.GL_TEXTURE_WRAP_T, wrap)):
            GL.glTexParameteri(GL.GL_TEXTURE_2D, parameter, value)
        return name

    def draw(self) -> None:
        from OpenGL import GL

        self.current()
        width, height = self.case.size
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.fbo)
        GL.glViewport(0, 0, width, height)
        GL.glClearColor(0, 0, 0, 0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glEnable(GL.GL_DEPTH_TEST)
        if self.cull:
            GL.glEnable(GL.GL_CULL_FACE)
        else:
            GL.glDisable(GL.GL_CULL_FACE)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixf(self.projection)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadMatrixf(self.view)  # lights are given in world space, after the view
        GL.glEnable(GL.GL_LIGHTING)
        GL.glShadeModel(GL.GL_FLAT if self.shade_model == "flat" else GL.GL_SMOOTH)
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                         GL.GL_SEPARATE_SPECULAR_COLOR if self.separate_specular
                         else GL.GL_SINGLE_COLOR)
        if self.texture_name is not None:
            GL.glEnable(GL.GL_TEXTURE_2D)
            GL.glBindTexture(GL.GL_TEXTURE_2D, self.texture_name)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_MODULATE)
            GL.glMatrixMode(GL.GL_TEXTURE)  # the texture's tiling
            GL.glLoadIdentity()
            GL.glScalef(*self.texture.scale, 1.0)  # type: ignore[union-attr]
            GL.glMatrixMode(GL.GL_MODELVIEW)
        for i, light in enumerate(self.lights):
            index = GL.GL_LIGHT0 + i
            GL.glEnable(index)
            GL.glLightfv(index, GL.GL_POSITION, (*light.direction, 0.0))
            GL.glLightfv(index, GL.GL_AMBIENT, (*light.ambient, 1.0))
            GL.glLightfv(index, GL.GL_DIFFUSE, (*light.diffuse, 1.0))
            GL.glLightfv(index, GL.GL_SPECULAR, (*light.specular, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_AMBIENT, (*MATERIAL.rho_a, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (*MATERIAL.diffuse, 1.0))
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (*MATERIAL.specular, 1.0))
        GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, MATERIAL.shininess)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, self.vbo)
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, self.ibo)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, GL.GL_FLOAT, self.stride, ctypes.c_void_p(0))
        GL.glNormalPointer(GL.GL_FLOAT, self.stride, ctypes.c_void_p(12))
        if self.texture_name is not None:
            GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
            GL.glTexCoordPointer(2, GL.GL_FLOAT, self.stride, ctypes.c_void_p(24))
        GL.glDrawElements(GL.GL_TRIANGLES, self.count, GL.GL_UNSIGNED_INT, ctypes.c_void_p(0))
        GL.glFinish()

    def read(self) -> np.ndarray:
        from OpenGL import GL

        self.current()
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.fbo)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        width, height = self.case.size
        GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, self.image)
        return np.flipud(self.image).copy()

    def close(self) -> None:
        from OpenGL import GL

        if getattr(self, "vbo", None):
            self.current()
            GL.glDeleteBuffers(2, [self.vbo, self.ibo])
            GL.glDeleteRenderbuffers(2, self.renderbuffers)
            GL.glDeleteFramebuffers(1, [self.fbo])
            if self.texture_name is not None:
                GL.glDeleteTextures([self.texture_name])
            self.vbo = None


class Pyrender(Peer):
    """pyrender's OffscreenRenderer (EGL), colour and depth as it always returns them."""

    name = "pyrender"

    def setup(self, case: Case) -> None:
        import pyrender
        import trimesh

        self.close()
        scene = case.scene("gouraud")
        mesh = trimesh.Trimesh(case.mesh.positions, case.mesh.faces,
                               vertex_normals=case.mesh.normals, process=False)
        material = pyrender.MetallicRoughnessMaterial(baseColorFactor=(*MATERIAL.diffuse, 1.0))
        self.scene = pyrender.Scene(ambient_light=(0.1, 0.1, 0.1))
        self.scene.add(pyrender.Mesh.from_trimesh(mesh, material=material, smooth=True))
        pose = np.linalg.inv(scene.camera.view_matrix())
        self.scene.add(pyrender.PerspectiveCamera(yfov=np.radians(45), znear=0.5, zfar=10.0,
                                                  aspectRatio=case.size[0] / case.size[1]),
                       pose=pose)
        for light in scene.lights:
            direction = np.asarray(light.direction, float)
            z = direction / np.linalg.norm(direction)
            x = np.cross([0.0, 1.0, 0.0], z)
            x = x / np.linalg.norm(x) if np.linalg.norm(x) > 1e-6 else np.array([1.0, 0, 0])
            light_pose = np.eye(4)
            light_pose[:3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
            self.scene.add(pyrender.DirectionalLight(intensity=3.0 / len(scene.lights)),
                           pose=light_pose)
        self.renderer = pyrender.OffscreenRenderer(*case.size)

    def draw(self) -> None:
        self.colour, _ = self.renderer.render(self.scene)  # pyrender always reads back

    def read(self) -> np.ndarray:
        return self.colour

    def close(self) -> None:
        if getattr(self, "renderer", None) is not None:
            self.renderer.delete()
            self.renderer = None


def pyrender_child(case_index: int, frames: int) -> None:
    """Time pyrender on one case in this (child) process; print JSON."""
    import json

    case = CASES()[case_index]
    peer = Pyrender()
    before = _rss()
    peer.setup(case)
    measure(peer, 3)
    memory = (_rss() - before) / 2**20
    draws, _ = measure(peer, frames)
    peer.close()
    print(json.dumps({"draws": draws, "memory": memory}))


def pyrender_times(case_index: int, frames: int) -> tuple[list[float], float]:
    import json

    out = subprocess.run([sys.executable, __file__, "--pyrender-child", str(case_index),
                          "--frames", str(frames)], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    result = json.loads(out.stdout.strip().splitlines()[-1])
    return result["draws"], float(result["memory"])


def CASES() -> list[Case]:
    sphere = meshes.sphere(1.0, (64, 64))
    big = meshes.sphere(1.0, (256, 200))
    return [Case("sphere 8k, 256x256", sphere, (256, 256), 1),
            Case("sphere 8k, 1024x1024", sphere, (1024, 1024), 1),
            Case("sphere 102k, 256x256", big, (256, 256), 1),
            Case("sphere 8k, 256x256, 4 lights", sphere, (256, 256), 4),
            Case("sphere 8k, 256x256, 8 lights", sphere, (256, 256), 8)]


def measure(peer: Peer, frames: int) -> tuple[list[float], list[float]]:
    draws, reads = [], []
    for _ in range(frames):
        started = time.perf_counter()
        peer.draw()
        draws.append(time.perf_counter() - started)
        started = time.perf_counter()
        peer.read()
        reads.append(time.perf_counter() - started)
    return draws, reads


def first_frame_seconds() -> float:
    code = ("import time; t = time.perf_counter(); import pyshade; "
            "pyshade.render('scenes/spot.toml'); print(time.perf_counter() - t)")
    times = []
    for _ in range(5):
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             cwd=ROOT, check=True)
        times.append(float(out.stdout.strip().splitlines()[-1]))
    return statistics.median(times)


def turntable_seconds(frames: int = 1000) -> tuple[float, str]:
    from pyshade.batch import render_batch, turntable

    case = Case("sphere", meshes.sphere(1.0, (64, 64)), (256, 256), 1)
    renderer = Renderer()
    with tempfile.TemporaryDirectory() as folder:
        result = render_batch(renderer, turntable(case.scene("gouraud"), frames), folder,
                              total=frames, progress=False)
        written = len(list(Path(folder).glob("*.png")))
    return result.seconds, f"{written} PNGs"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--markdown", type=Path)
    parser.add_argument("--pyrender-child", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.pyrender_child is not None:
        pyrender_child(args.pyrender_child, args.frames * args.rounds)
        return

    renderer = Renderer("egl")
    cases = CASES()
    peers: list[Peer] = [Pyshade(renderer, s) for s in ("gouraud", "phong", "flat")]
    peers.append(Pyshade(renderer, "phong", cull=False))
    peers += [Floor(renderer), Floor(renderer, cull=True)]
    missing = []
    try:
        peers += [FixedFunction(), FixedFunction(cull=True)]
    except Exception as exc:  # an optional peer that cannot start is reported, not fatal
        missing.append(f"Mesa fixed function: {type(exc).__name__}: {exc}")
    # Only look for pyrender here: importing it would query GL with this process's contexts.
    with_pyrender = importlib.util.find_spec("pyrender") is not None
    if not with_pyrender:
        missing.append("pyrender: not installed (pip install -e '.[peers]')")

    lines = ["| scene | renderer | frame ms | readback ms | total ms | memory MiB | "
             "/ pyshade gouraud | / fixed function | / FF culled |",
             "|---|---|---|---|---|---|---|---|---|"]
    for case_index, case in enumerate(cases):
        results: dict[str, tuple[list[float], list[float], float]] = {}
        for peer in peers:
            before = _rss()
            peer.setup(case)
            measure(peer, 3)  # warm up: compile, JIT, allocate
            results[peer.name] = ([], [], (_rss() - before) / 2**20)
        for _ in range(args.rounds):  # alternate, so drift hits everyone alike
            for peer in peers:
                draws, reads = measure(peer, args.frames)
                results[peer.name][0].extend(draws)
                results[peer.name][1].extend(reads)
        if with_pyrender:
            draws, memory = pyrender_times(case_index, args.frames * args.rounds)
            results["pyrender (child process; readback inside)"] = (draws, [0.0], memory)

        def total(name: str, results: dict[str, tuple[list[float], list[float], float]]
                  = results) -> float:
            draws, reads, _ = results[name]
            return statistics.median(draws) + statistics.median(reads)

        base = total("pyshade gouraud")
        fixed = total("Mesa fixed function") if "Mesa fixed function" in results else None
        culled_name = "Mesa fixed function, back faces culled"
        culled = total(culled_name) if culled_name in results else None
        for name, (draws, reads, memory) in results.items():
            ratio_ff = f"{total(name) / fixed:.2f}" if fixed else "-"
            ratio_culled = f"{total(name) / culled:.2f}" if culled else "-"
            lines.append(f"| {case.name} | {name} | {1000 * statistics.median(draws):.2f} | "
                         f"{1000 * statistics.median(reads):.2f} | {1000 * total(name):.2f} | "
                         f"{memory:.1f} | {total(name) / base:.2f} | {ratio_ff} | "
                         f"{ratio_culled} |")
    for peer in peers:
        peer.close()
    first = first_frame_seconds()
    spin, files = turntable_seconds()
    lines += ["", f"import + context + first frame (scenes/spot.toml, fresh process, median of "
              f"5): {first:.3f} s", f"1000-frame turntable, sphere 8k at 256x256, to PNGs: "
              f"{spin:.2f} s ({files})"]
    if missing:
        lines += ["", "not measured: " + "; ".join(missing)]
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        args.markdown.write_text(text + "\n")


if __name__ == "__main__":
    main()
