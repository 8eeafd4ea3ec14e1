"""The GPU renderer: a scene in, an (H, W, 4) NumPy image out.

One :class:`Renderer` per backend and process holds the GL context's long-lived
resources, each kind in a named cache of its registry (pyshade.gpu): compiled programs
(one per :class:`~pyshade.variant.source.ShaderFeatures`), vertex and index buffers (one
per mesh, least recently used evicted past a limit), render targets (one per output plan,
size and format, the same), textures, shadow maps. A frame is checked here, planned by
pyshade.plan (everything it does, readback included) and run by the one frame executor
(pyshade.render.executor) with a draw context the drawers get instead of the Renderer.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator
from contextlib import AbstractContextManager
from dataclasses import replace
from pathlib import Path
from typing import Any, Literal

import moderngl
import numpy as np
import numpy.typing as npt

from ..errors import RenderError, did_you_mean
from ..gpu.context import (
    draw_chunk,
    get_context,
    gl_flush,
    pack_invert,
    pipelines_readback,
    resolve_backend,
)
from ..gpu.current import CurrentContext
from ..gpu.gl_state import GlState
from ..gpu.meshes import GpuMeshes
from ..gpu.plan_target import PlanTarget, plan_target_bytes
from ..gpu.programs import Programs
from ..gpu.registry import Cache, CacheLimit, CacheStats, Registry
from ..gpu.std140 import LIGHT_DTYPE
from ..gpu.targets import MirrorTargets, ShadowMaps, Targets
from ..gpu.textures import GpuTextures
from ..gpu.uniforms import UniformBlocks
from ..outputs.encoding import Encoding, check_encoding
from ..outputs.images import IMAGE_FORMATS, image_format, save_png
from ..plan import FramePlan, plan_frame
from ..plan.outputs import OutputPlan, PlanKey
from ..plan.plan import same_but_cameras
from ..scene import MAX_IMAGE_SIDE, Camera, Scene, load_scene
from ..scene.checked_parts import RENDERED_PARTS
from ..scene.meshes import check_texture_coordinates
from ..scene.model import validate, validate_view
from ..variant.report import VariantReport
from ..variant.source import ShaderFeatures
from ..variant.switch_table import UBER_MAX_LIGHTS
from .draw.context import DrawChunkLimit, DrawChunks, DrawContext
from .executor import FrameExecutor
from .frame import OUTPUTS, Frame
from .srgb_pass import SrgbPass

OutputType = Literal["uint8", "float16", "float32"]
OUTPUT_TYPES: tuple[str, ...] = ("uint8", "float16", "float32")
MSAA_SAMPLES: tuple[int, ...] = (0, 2, 4, 8)
_COLOUR_ONLY = OutputPlan.of(set())  # draw and read_back: colour alone

__all__ = ["IMAGE_FORMATS", "MSAA_SAMPLES", "OUTPUTS", "OUTPUT_TYPES", "Frame", "OutputType",
           "Renderer", "get_renderer", "image_format", "render", "render_frame", "save_png"]


class Renderer:
    """Renders scenes on one headless context, keeping GPU resources across frames.

    Every long-lived GL object is in one named cache of :attr:`caches` (pyshade.gpu):
    ``live_objects``, ``gpu_memory``, ``cache_stats`` and ``release`` read that registry.
    """

    # Skip back faces where they are hidden anyway (pyshade.plan.culling): same pixels,
    # less work. False draws every face, as a naive renderer would (for comparisons).
    cull_hidden_back_faces = True

    def __init__(self, backend: str | None = None, *, context: moderngl.Context | None = None,
                 shader_root: Path | None = None) -> None:
        """A renderer on ``backend``'s headless context, or on ``context``: a context the
        host app created and keeps current (a window's, from ``moderngl.create_context()``),
        whose backend is then named "window". ``shader_root``: the GLSL folder to compile
        from (default: pyshade's shaders/)."""
        self.backend: str  # the headless backend's name, or "window"
        if context is None:
            self.ctx, self.backend = get_context(backend)
        else:
            self.ctx, self.backend = context, "window"
        self.shader_root = shader_root
        self._current = CurrentContext(self.ctx, external=context is not None)
        with self.current():
            max_side = min(int(self.ctx.info["GL_MAX_RENDERBUFFER_SIZE"]),
                           *(int(v) for v in self.ctx.info["GL_MAX_VIEWPORT_DIMS"]))
            self.max_samples = int(self.ctx.max_samples)
            max_texture = int(self.ctx.info["GL_MAX_TEXTURE_SIZE"])
            block_alignment = int(self.ctx.info["GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT"])
            self.max_block_bytes = int(self.ctx.info["GL_MAX_UNIFORM_BLOCK_SIZE"])
            # iter_views' default: double-buffered readback, where the driver overlaps it.
            self.pipelines_readback = pipelines_readback(str(self.ctx.info["GL_RENDERER"]))
            flush = gl_flush(self.backend)
            chunks = DrawChunks(draw_chunk(str(self.ctx.info["GL_RENDERER"]))
                                if flush is not None else 0, flush)  # no glFlush, no parts
            inverted = pack_invert(self.backend, self.ctx.extensions)
        self.caches = Registry()  # every long-lived GL object, in one named cache each
        self.gl_state = GlState(self.ctx)  # what the passes enabled (pyshade.gpu.gl_state)
        self.programs = Programs(self.ctx, self.caches, shader_root)
        self.meshes = GpuMeshes(self.ctx, self.caches)
        self.targets = Targets(self.ctx, self.caches, max_side, self.backend)
        self.textures = GpuTextures(self.ctx, self.caches)
        self.blocks = UniformBlocks(self.ctx, self.caches)
        self.shadow_maps = ShadowMaps(self.ctx, self.caches, max_texture)
        self.mirror_targets = MirrorTargets(self.ctx, self.caches)
        encode_passes: Cache[str, SrgbPass] = self.caches.add(Cache(
            "encode_passes", SrgbPass.release, policy="keep", objects=SrgbPass.live_objects,
            nbytes=lambda _, encode: encode.nbytes(), memory="render_targets"))
        # What the pass drawers get instead of this renderer (pyshade.render.draw.context).
        self.draw_context = DrawContext(
            ctx=self.ctx, gl_state=self.gl_state, programs=self.programs, meshes=self.meshes,
            textures=self.textures, blocks=self.blocks, shadow_maps=self.shadow_maps,
            mirror_targets=self.mirror_targets, block_alignment=block_alignment,
            chunks=chunks)
        self.executor = FrameExecutor(self.draw_context, encode_passes, self.backend,
                                      self.caches, flush, inverted)
        # The last frame's plan: render() of the same scene from another camera (the loop
        # users coming from pyrender write) takes over its camera-free parts, as
        # iter_views does (plan_frame's again=, which checks that only the camera changed).
        self._last_plan: FramePlan | None = None
        # frame_plan's checked outputs and encoding, by its arguments.
        self._readbacks: dict[tuple[object, ...], tuple[OutputPlan, Encoding]] = {}
        # The last scene that passed its rules here: the same scene from another camera
        # (scene.seen_by) then runs only the rules a camera can break (validate_view).
        self._last_checked: Scene | None = None

    def current(self) -> AbstractContextManager[None]:
        """Make the context current for the block; re-entrant (pyshade.gpu.current)."""
        return self._current()

    @property
    def shadow_passes(self) -> int:
        """Shadow maps drawn so far (one per light per redraw)."""
        return self.draw_context.counters.shadow_passes

    # ------------------------------------------------------------------ resources
    # The cache limits, settable (a lower one takes effect at the cache's next addition).
    max_meshes = CacheLimit("meshes")  # meshes' buffers kept (least recently used evicted)
    max_targets = CacheLimit("targets")  # render targets kept (the same)
    max_textures = CacheLimit("textures")  # textures kept (the same)
    draw_chunk = DrawChunkLimit()  # triangles per draw call of a large object (0: whole)

    def program(self, features: ShaderFeatures) -> moderngl.Program:
        """The compiled program for a variant, compiled on first use only."""
        with self.current():
            return self.programs.get(features)

    def reload_shaders(self) -> int:
        """Recompile every program this renderer holds from the GLSL files as they are now
        and return how many. All or nothing: if one fails, the
        :class:`~pyshade.errors.ShaderCompileError` (naming the original file and line)
        propagates and every old program stays in use."""
        with self.current():
            # Vertex arrays are bound to a program: those of a replaced one go with it.
            reloaded = self.programs.reload(self.meshes.forget_program)
            self.shadow_maps.forget_contents()  # drawn by the old depth program
            return reloaded

    def gpu_memory(self, scene: Scene | None = None, *, dtype: OutputType = "uint8",
                   samples: int = 0, pipelined: bool = False) -> dict[str, int]:
        """Bytes of GPU resources: vertex/index buffers and render targets.

        With ``scene``: what that scene's frame uses (its meshes, its target in ``dtype``
        with ``samples``; with ``pipelined``, the two targets ``iter_views`` draws and
        reads alternately); without: everything this renderer holds now, by kind
        ("buffers": mesh and uniform buffers, "render_targets": every target including
        shadow maps and targets lent to a pipeline, "textures").
        """
        if scene is None:
            return {"buffers": 0, "render_targets": 0, **self.caches.memory()}
        unique = {obj.mesh.key: obj.mesh for obj in scene.objects}.values()
        buffers = sum(m.positions.nbytes + m.normals.nbytes + m.faces.nbytes
                      + sum(a.nbytes for a in (m.uvs, m.colors) if a is not None)
                      for m in unique)
        target = plan_target_bytes(PlanKey(*scene.camera.size, dtype, samples, ()))
        return {"buffers": buffers, "render_targets": target * (2 if pipelined else 1)}

    def live_objects(self) -> int:
        """The number of GL objects this renderer holds (programs, buffers, targets, ...)."""
        return self.caches.live_objects()

    def cache_stats(self) -> dict[str, CacheStats]:
        """Each cache's limit, policy, hits, misses, evictions, entries, GL objects and
        bytes (where known), by cache name."""
        return self.caches.stats()

    def forget_images(self) -> None:
        """Release the GPU copies of textures and environment maps, so the next frame
        uploads them from their files again (for a file changed under the same name)."""
        with self.current():
            self.caches.release(memory="textures")  # images, cube maps (and the blank)

    def release(self) -> None:
        """Release every GL object this renderer created (the context stays)."""
        self._last_plan = self._last_checked = None  # nor does it hold the last scene
        self.executor.last_pass = None
        with self.current():
            self.caches.release()

    def explain(self, scene: Scene, *, surface_outputs: bool = False) -> list[VariantReport]:
        """What each draw of ``scene``'s frame plan is drawn with, and whether it was
        compiled now: the main pass's objects, the mirror pass's (named "... (in the
        mirror)"), then one entry for the shadow maps (one program draws them all).

        Call before rendering to see cache state: ``cached`` is true when this process
        had already compiled the variant.
        """
        from .explain import explain_plan

        scene = scene.prepared()
        validate(scene)
        with self.current():
            return explain_plan(self.programs,
                                self.frame_plan(scene, surface_outputs=surface_outputs))

    # ------------------------------------------------------------------ drawing
    def render(self, scene: Scene, *, size: tuple[int, int] | None = None,
               dtype: OutputType = "uint8", surface_outputs: bool = False,
               uber: bool = False, samples: int = 0,
               outputs: tuple[str, ...] = ("color",), encoding: Encoding | None = None
               ) -> Frame:
        """Render ``scene``; ``size`` (width, height) overrides the camera's size.

        ``dtype``: the render target, RGBA8 (``uint8``, clamped), RGBA16F or RGBA32F
        (returned as float32, unclamped). ``samples``: MSAA samples (0, 2, 4, 8), resolved
        before readback. ``outputs``: any of OUTPUTS, written by the same pass into
        several render targets and returned in ``Frame.outputs``. ``uber=True`` draws
        with the one program that holds every feature behind uniforms (same pixels).
        ``encoding``: "linear" or "srgb" (None: the scene's ``output_encoding``); an 8-bit
        sRGB image is drawn in float32 and encoded on the GPU (pyshade.render.srgb_pass).
        """
        size, scene = self.check(scene, size, dtype, samples, uber)
        if surface_outputs and "albedo" in outputs:
            # The raw surface planes hold no material, so the surface route cannot derive
            # the albedo on the CPU: a second pass draws it as a planned data output.
            frame = self.render(scene, size=size, dtype=dtype, surface_outputs=True,
                                uber=uber, samples=samples, encoding=encoding,
                                outputs=tuple(o for o in outputs if o != "albedo"))
            albedo = self.render(scene, size=size, dtype=dtype, uber=uber, samples=samples,
                                 outputs=("albedo",)).outputs["albedo"]
            return replace(frame, outputs={**frame.outputs, "albedo": albedo})
        plan = self.frame_plan(scene, size=size, dtype=dtype, samples=samples, uber=uber,
                               outputs=outputs, surface_outputs=surface_outputs,
                               encoding=encoding)
        with self.current():
            return self.executor.execute(plan, self.targets.get(plan.target)).frames()[0]

    def frame_plan(self, scene: Scene, *, size: tuple[int, int] | None = None,
                   dtype: OutputType = "uint8", samples: int = 0, uber: bool = False,
                   outputs: tuple[str, ...] = ("color",), surface_outputs: bool = False,
                   encoding: Encoding | None = None) -> FramePlan:
        """The plan ``render`` draws ``scene`` (checked and prepared) with these arguments:
        its passes, target, programs, MSAA resolve, sRGB encoding and readback (see
        pyshade.plan.plan_frame; back faces culled by this renderer's
        ``cull_hidden_back_faces``)."""
        readback, checked = _checked_readback(self._readbacks, outputs, samples,
                                              surface_outputs, encoding, scene)
        # 8-bit sRGB is drawn in float32 and its colour encoded by the GPU pass; the other
        # planes are the linear render's, whatever the encoding.
        plan = plan_frame(scene, surface=bool(readback.attachments), outputs=readback.data,
                          readback=readback, size=size, dtype=dtype, samples=samples,
                          uber=uber, encoding=checked,
                          cull_hidden_back_faces=self.cull_hidden_back_faces,
                          again=self._last_plan)
        self._last_plan = plan
        return plan

    def render_views(self, scene: Scene, cameras: Iterable[Camera] | None = None,
                     **kwargs: Any) -> dict[str, Frame]:
        """Render ``scene`` from each camera (default: its own, ``scene.views()``), by
        camera name; see :meth:`iter_views` (camera names must differ)."""
        frames: dict[str, Frame] = {}
        for frame in self.iter_views(scene, cameras, **kwargs):
            if frame.camera in frames:
                raise RenderError(f"two cameras are named {frame.camera!r}; give each its "
                                  "own name, or use iter_views, which keeps the order")
            frames[frame.camera] = frame
        return frames

    def iter_views(self, scene: Scene, cameras: Iterable[Camera] | None = None,
                   **kwargs: Any) -> Iterator[Frame]:
        """Frames of ``scene`` seen by each camera in turn, each equal to ``render`` of
        ``scene.seen_by(camera)``; what does not depend on the camera (uploaded meshes,
        programs, materials, shadow maps) is kept; where the driver overlaps the two
        (``pipelines_readback``: a GPU) view k - 1 is read back while view k is drawn,
        elsewhere view k - 1 is converted and view k + 1 planned (pyshade.render.views)."""
        from .views import iter_views

        return iter_views(self, scene, cameras, **kwargs)

    def draw(self, scene: Scene, *, size: tuple[int, int] | None = None,
             dtype: OutputType = "uint8", uber: bool = False, samples: int = 0) -> None:
        """Draw ``scene`` into its render target and wait for the GPU, without readback.

        For timing the GPU work alone (``render`` = ``draw`` + ``read_back``), and for a
        window that copies the drawn framebuffer (``drawn_framebuffer``).
        """
        size, scene = self.check(scene, size, dtype, samples, uber)
        plan = plan_frame(scene, readback=_COLOUR_ONLY, size=size, dtype=dtype,
                          samples=samples, uber=uber,
                          cull_hidden_back_faces=self.cull_hidden_back_faces)
        with self.current():
            self.executor.execute(plan, self.targets.get(plan.target))
            self.ctx.finish()

    def read_back(self, *, size: tuple[int, int], dtype: OutputType = "uint8",
                  samples: int = 0) -> Frame:
        """Read back the last ``draw`` of that size and format (for timing readback alone)."""
        with self.current():
            planes = self._drawn(size, dtype, samples).read(_COLOUR_ONLY)
        return Frame(color=planes["color"], backend=self.backend)  # type: ignore[arg-type]

    def drawn_framebuffer(self, *, size: tuple[int, int], dtype: OutputType = "uint8",
                          samples: int = 0) -> moderngl.Framebuffer:
        """The single-sample framebuffer holding the last ``draw`` of that size and format
        (resolved with MSAA), for a host to copy into its window with
        ``ctx.copy_framebuffer(ctx.screen, ...)`` instead of reading it back."""
        with self.current():
            return self._drawn(size, dtype, samples).read_framebuffer

    def _drawn(self, size: tuple[int, int], dtype: str, samples: int) -> PlanTarget:
        width, height = check_size(size)
        return self.targets.get(PlanKey(width, height, dtype, samples, ()))

    def check(self, scene: Scene, size: tuple[int, int] | None, dtype: str, samples: int,
              uber: bool) -> tuple[tuple[int, int], Scene]:
        """The size to draw and the prepared scene, once the arguments, the scene's rules
        and this driver's limits (MSAA samples, uniform block bytes) allow them."""
        if dtype not in OUTPUT_TYPES:
            raise RenderError(f"dtype {dtype!r} is not supported; use one of "
                              + ", ".join(repr(t) for t in OUTPUT_TYPES)
                              + did_you_mean(str(dtype), OUTPUT_TYPES))
        if samples not in MSAA_SAMPLES or samples > self.max_samples:
            raise RenderError(f"samples={samples!r}: MSAA takes 0, 2, 4 or 8 samples (this "
                              f"driver: at most {self.max_samples})")
        size = check_size(size or scene.camera.size)
        scene = scene.prepared()
        if uber:
            _check_uber(scene)
        last = self._last_checked
        if last is not None and not scene.cameras and same_but_cameras(last, scene):
            # The scene that passed, seen by one other camera: only the camera's own rules
            # can fail (validate_view says why), reported as validate would report them;
            # the texture coordinates and the lights' block passed with ``last``.
            validate_view(last, scene.camera)
            return size, scene
        self._last_checked = None  # until every check below has passed for this scene
        validate(scene, parts=RENDERED_PARTS)
        check_texture_coordinates(scene)
        lights = len(scene.directed_lights())
        if lights * LIGHT_DTYPE.itemsize > self.max_block_bytes:
            most = self.max_block_bytes // LIGHT_DTYPE.itemsize
            raise RenderError(
                f"the scene has {lights} lights: their uniform block needs "
                f"{lights * LIGHT_DTYPE.itemsize} bytes and this GL driver's hold at most "
                f"{self.max_block_bytes} ({most} lights of {LIGHT_DTYPE.itemsize} bytes); "
                "use fewer lights (ambient lights do not count: they merge into one term)")
        self._last_checked = scene
        return size, scene


def check_size(size: tuple[int, int]) -> tuple[int, int]:
    """``size`` as (width, height) in whole pixels, each side 1..MAX_IMAGE_SIDE."""
    ok = (isinstance(size, tuple | list) and len(size) == 2
          and all(isinstance(v, int | np.integer) and not isinstance(v, bool) for v in size))
    if not ok:
        raise RenderError(f"size must be (width, height) in whole pixels, got {size!r}")
    width, height = int(size[0]), int(size[1])
    if not (1 <= width <= MAX_IMAGE_SIDE and 1 <= height <= MAX_IMAGE_SIDE):
        raise RenderError(f"size {width}x{height} is impossible: each side must be 1.."
                          f"{MAX_IMAGE_SIDE} pixels")
    return (width, height)


def check_outputs(outputs: tuple[str, ...], samples: int, scene: Scene) -> set[str]:
    """The outputs asked for, once each is known and can be drawn with these settings."""
    if isinstance(outputs, str):
        outputs = (outputs,)
    unknown = [name for name in outputs if name not in OUTPUTS]
    if unknown:
        raise RenderError(f"unknown output {unknown[0]!r}; outputs are "
                          + ", ".join(OUTPUTS) + did_you_mean(str(unknown[0]), OUTPUTS))
    wanted = set(outputs)
    if "window_depth" in wanted and samples:
        raise RenderError("window_depth reads the depth buffer, which MSAA keeps per sample; "
                          "render it with samples=0")
    if "alpha" in wanted and scene.background[3] >= 1.0:
        raise RenderError("alpha coverage is read from the colour's alpha, which an opaque "
                          "background (alpha 1) hides; set render.background's alpha below 1")
    return wanted


def _checked_readback(held: dict[tuple[object, ...], tuple[OutputPlan, Encoding]],
                      outputs: tuple[str, ...], samples: int, surface_outputs: bool,
                      encoding: Encoding | None, scene: Scene) -> tuple[OutputPlan, Encoding]:
    """The output plan read back and the encoding checked, decided once per kind of call
    and kept in ``held``: a render loop asks with the same arguments every view (the
    scene's part of the rules: whether its background is opaque, which the alpha output
    needs not to be)."""
    asked = scene.output_encoding if encoding is None else encoding
    key = (outputs, samples, surface_outputs, asked, scene.background[3] >= 1.0)
    try:
        known = held.get(key) if type(outputs) is tuple else None
    except TypeError:  # something unhashable: the checks below name what is wrong
        known, keep = None, False
    else:
        keep = type(outputs) is tuple
    if known is None:
        wanted = check_outputs(outputs, samples, scene)
        known = (OutputPlan.of(wanted, surface=surface_outputs), check_encoding(asked))
        if keep and len(held) < 64:
            held[key] = known
    return known


def _check_uber(scene: Scene) -> None:
    if any(light.casts_shadows for light in scene.lights) and any(
            o.shading in ("gouraud", "flat") for o in scene.objects):
        raise RenderError("the uber program shadows Phong surfaces only; render Gouraud or "
                          "flat objects under shadow-casting lights specialised")
    if scene.lighting == "gl21":
        raise RenderError("the uber program holds pyshade's own lighting; a lighting = "
                          "\"gl21\" scene always uses its compatibility program")
    if len(scene.directed_lights()) > UBER_MAX_LIGHTS:
        raise RenderError(f"the uber program has room for {UBER_MAX_LIGHTS} lights, the scene "
                          f"has {len(scene.directed_lights())}; render it specialised")


_renderers: dict[str, Renderer] = {}


def get_renderer(backend: str | None = None) -> Renderer:
    """The process's shared renderer for a backend (``None``: PYSHADE_BACKEND, then auto)."""
    for name in resolve_backend(backend):
        if name in _renderers:
            return _renderers[name]
    renderer = Renderer(backend)
    _renderers[renderer.backend] = renderer
    return renderer


def _as_scene(scene: Any) -> Scene:
    """A Scene, a TOML scene file or a model file by path (the suffix decides,
    pyshade.scene.files.load_scene), or a trimesh.Scene / trimesh.Trimesh."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, str | os.PathLike):
        return load_scene(Path(scene))
    import trimesh

    if isinstance(scene, trimesh.Scene | trimesh.Trimesh):
        from ..scene.from_trimesh import scene_from_trimesh

        return scene_from_trimesh(scene)
    raise RenderError(f"cannot render a {type(scene).__name__}; give a pyshade Scene, a TOML "
                      "scene file or model file by path (pyshade.scene.files), or a trimesh "
                      "Scene or Trimesh")
def render_frame(scene: Any, *, size: tuple[int, int] | None = None,
                 backend: str | None = None, dtype: OutputType = "uint8", samples: int = 0,
                 outputs: tuple[str, ...] = ("color",), surface_outputs: bool = False,
                 encoding: Encoding | None = None) -> Frame:
    """Render a scene (a Scene, a TOML file, or a trimesh Scene / Trimesh) on the shared
    renderer of ``backend`` and return the :class:`Frame` (``outputs`` in
    ``Frame.outputs``; see :data:`OUTPUTS`). ``encoding``: "linear" or "srgb" for 8-bit
    colour (None: the scene's ``output_encoding``; float colour stays linear).

    >>> import pyshade
    >>> frame = pyshade.render_frame("scenes/spot.toml", size=(32, 24), outputs=("depth",))
    >>> frame.outputs["depth"].shape, float(frame.outputs["depth"].max()) > 0
    ((24, 32), True)
    """
    return get_renderer(backend).render(_as_scene(scene), size=size, dtype=dtype,
                                        samples=samples, outputs=outputs,
                                        surface_outputs=surface_outputs, encoding=encoding)


def render(scene: Any, *, size: tuple[int, int] | None = None, backend: str | None = None,
           dtype: OutputType = "uint8", samples: int = 0,
           encoding: Encoding | None = None) -> npt.NDArray[np.uint8] | npt.NDArray[np.float32]:
    """Render a scene and return its colour image, (H, W, 4), row 0 at the top.

    8-bit output is ``round(clamp(I, 0, 1) * 255)``; ``dtype="float16"`` or ``"float32"``
    keeps the unclamped intensities; ``samples`` is MSAA (0, 2, 4, 8). ``encoding="srgb"``
    makes 8-bit output ``round(encode_srgb(clamp(I, 0, 1)) * 255)`` (None: the scene's
    ``output_encoding``, "linear" by default; float output stays linear).

    >>> import pyshade
    >>> image = pyshade.render("scenes/showcase.toml", size=(64, 48))
    >>> image.shape, image.dtype
    ((48, 64, 4), dtype('uint8'))
    """
    return render_frame(scene, size=size, backend=backend, dtype=dtype, samples=samples,
                        encoding=encoding).color

