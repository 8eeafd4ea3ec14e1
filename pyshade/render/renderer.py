"""The GPU renderer: a scene in, an (H, W, 4) NumPy image out.

One :class:`Renderer` per backend and process holds the GL context's long-lived
resources, each kind in a named cache of its registry (pyshade.gpu): compiled programs
(one per :class:`~pyshade.variant.source.ShaderFeatures`), vertex and index buffers (one per
mesh, least recently used evicted past a limit), render targets (one per output plan,
size and format, the same), textures, shadow maps. A frame sets uniforms, draws and reads
back into preallocated arrays; nothing per frame is proportional to the mesh size.
"""

from __future__ import annotations

import io
import os
from collections.abc import Iterable, Iterator
from contextlib import AbstractContextManager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal, cast

import moderngl
import numpy as np
import numpy.typing as npt
from PIL import Image
from PIL.PngImagePlugin import PngInfo

from ..errors import RenderError
from ..gpu.context import get_context, resolve_backend
from ..gpu.current import CurrentContext
from ..gpu.gl_state import GL_CLIP_DISTANCE0 as GL_CLIP_DISTANCE0  # importable here as before
from ..gpu.gl_state import GlState
from ..gpu.meshes import GpuMeshes
from ..gpu.plan_target import PlanKey, PlanTarget, plan_target_bytes
from ..gpu.programs import Programs
from ..gpu.registry import Cache, CacheLimit, CacheStats, Registry
from ..gpu.std140 import (
    LIGHT_DTYPE,
)
from ..gpu.targets import (
    ShadowTarget,
    Targets,
    mirror_target_cache,
    new_shadow_map,
    shadow_map_cache,
)
from ..gpu.textures import GpuTextures
from ..gpu.uniforms import UniformBlocks
from ..gpu.units import ENVIRONMENT_UNIT as ENVIRONMENT_UNIT
from ..gpu.units import FIRST_SHADOW_UNIT as FIRST_SHADOW_UNIT
from ..gpu.units import MAP_UNITS as MAP_UNITS
from ..gpu.units import MATERIAL_BYTES as MATERIAL_BYTES
from ..gpu.units import MIRROR_UNIT as MIRROR_UNIT
from ..gpu.units import TEXTURE_UNIT as TEXTURE_UNIT
from ..outputs.atomic import write_atomically
from ..outputs.encoding import Encoding, check_encoding
from ..plan import FramePlan, plan_frame
from ..plan import features_for as features_for
from ..plan import light_view_projection as light_view_projection
from ..plan import point_light_faces as point_light_faces
from ..plan.light_views import CUBE_FACE_AXES as CUBE_FACE_AXES
from ..plan.outputs import OutputPlan
from ..scene import (
    MAX_IMAGE_SIDE,
    Camera,
    Scene,
    load_scene,
)
from ..scene.model import validate
from ..variant.output_layout import RAW_SURFACE_PLANES
from ..variant.report import VariantReport
from ..variant.source import (
    UBER_MAX_LIGHTS,
    ShaderFeatures,
)
from .executor import execute_plan
from .readback import coverage, object_ids, surface_outputs
from .srgb_pass import SrgbPass

OutputType = Literal["uint8", "float16", "float32"]
OUTPUT_TYPES: tuple[str, ...] = ("uint8", "float16", "float32")
_GL_DTYPES = {"uint8": "f1", "float16": "f2", "float32": "f4"}
_NUMPY_DTYPES = {"uint8": np.uint8, "float16": np.float16, "float32": np.float32}
MSAA_SAMPLES: tuple[int, ...] = (0, 2, 4, 8)


@dataclass(frozen=True)
class Frame:
    """A rendered image and, on request, the per-pixel inputs the shader lit with.

    ``color`` is (H, W, 4), uint8 or float32, row 0 at the top. With surface outputs,
    ``position`` and ``normal`` are (H, W, 3) float32 world-space values (the normal as
    interpolated, before re-normalisation) and ``object_id`` is (H, W) with 0 for the
    background and i + 1 for ``scene.objects[i]``.
    """

    color: npt.NDArray[np.uint8] | npt.NDArray[np.float32]
    backend: str
    position: npt.NDArray[np.float32] | None = None
    normal: npt.NDArray[np.float32] | None = None
    object_id: npt.NDArray[np.int32] | None = None
    uv: npt.NDArray[np.float32] | None = None  # texture coordinates as the shader sampled
    # The first shadow-casting light's visibility (1 without shadows, and for wireframes).
    visibility: npt.NDArray[np.float32] | None = None
    # The outputs asked for with ``outputs=`` (see OUTPUTS), by name.
    outputs: dict[str, npt.NDArray[np.generic]] = field(default_factory=dict)
    camera: str = "camera"
    # The output encoding asked for (pyshade.outputs.encoding): 8-bit ``color`` holds it; float
    # ``color`` stays linear, and 8/16-bit files written from it apply it.
    encoding: Encoding = "linear"

    def _repr_png_(self) -> bytes:
        from ..outputs.notebook import frame_png

        return frame_png(self)

    def _repr_html_(self) -> str:
        from ..outputs.notebook import frame_html

        return frame_html(self)


# What ``render(..., outputs=...)`` can return; background values in brackets:
OUTPUTS: dict[str, str] = {
    "color": "the lit image, (H, W, 4) [the scene's background colour]",
    "depth": "distance along the camera's viewing axis in scene units, (H, W) float32 [0]",
    "window_depth": "the depth buffer's normalised window depth in [0, 1], (H, W) float32 [1]",
    "normal": "unit world-space surface normal as modelled (the face normal for flat "
              "shading, the interpolated vertex normal for compatibility mode's GL_FLAT; "
              "not flipped toward the eye), (H, W, 3) float32 [0, 0, 0]",
    "position": "world-space position, (H, W, 3) float32 [0, 0, 0]",
    "mask": "object id, i + 1 for scene.objects[i], (H, W) int32 [0]",
    "alpha": "coverage in [0, 1] (fractional at edges with MSAA), (H, W) float32 [0]",
    "uv": "texture coordinates as the shader sampled them, (H, W, 2) float32 [0, 0]",
}
SURFACE_PLANES = len(RAW_SURFACE_PLANES)  # position + id, normal + primitive id, uv


class Renderer:
    """Renders scenes on one headless context, keeping GPU resources across frames.

    Every long-lived GL object is in one named cache of :attr:`caches` (pyshade.gpu):
    ``live_objects``, ``gpu_memory``, ``cache_stats`` and ``release`` read that registry.
    """

    # Skip back faces where they are hidden anyway (pyshade.plan.culling): same pixels, less
    # work. False draws every face, as a naive renderer would (for comparisons).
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
            self._max_side = min(
                int(self.ctx.info["GL_MAX_RENDERBUFFER_SIZE"]),
                *(int(v) for v in self.ctx.info["GL_MAX_VIEWPORT_DIMS"]),
            )
            self.max_samples = int(self.ctx.max_samples)
            self._max_texture = int(self.ctx.info["GL_MAX_TEXTURE_SIZE"])
            self._block_alignment = int(self.ctx.info["GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT"])
            self._max_block_bytes = int(self.ctx.info["GL_MAX_UNIFORM_BLOCK_SIZE"])
        self.caches = Registry()  # every long-lived GL object, in one named cache each
        self.gl_state = GlState(self.ctx)  # what the passes enabled (pyshade.gpu.gl_state)
        self.programs = Programs(self.ctx, self.caches, shader_root)
        self.meshes = GpuMeshes(self.ctx, self.caches)
        self.targets = Targets(self.ctx, self.caches, self._max_side, self.backend)
        self.textures = GpuTextures(self.ctx, self.caches)
        self.blocks = UniformBlocks(self.ctx, self.caches)
        self._shadow_maps = self.caches.add(shadow_map_cache())
        self._mirror_targets = self.caches.add(mirror_target_cache())
        self._encode_passes: Cache[str, SrgbPass] = self.caches.add(Cache(
            "encode_passes", SrgbPass.release, policy="keep", objects=SrgbPass.live_objects,
            nbytes=lambda _, encode: encode.nbytes(), memory="render_targets"))
        self.shadow_passes = 0  # shadow maps drawn so far (one per light per redraw)

    def current(self) -> AbstractContextManager[None]:
        """Make the context current for the block; re-entrant (pyshade.gpu.current)."""
        return self._current()

    # ------------------------------------------------------------------ resources
    # The cache limits, settable (a lower one takes effect at the cache's next addition).
    max_meshes = CacheLimit("meshes")  # meshes' buffers kept (least recently used evicted)
    max_targets = CacheLimit("targets")  # render targets kept (the same)
    max_textures = CacheLimit("textures")  # textures kept (the same)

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
            for shadow_map in self._shadow_maps.values():
                shadow_map.holds = None  # drawn by the old depth program: draw them again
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
        with self.current():
            self.caches.release()

    def _encode_pass(self) -> SrgbPass:
        return self._encode_passes.use_or_add(
            "srgb", lambda: SrgbPass(self.ctx, self.shader_root, self.gl_state))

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
        return explain_plan(self, self.frame_plan(scene, surface=surface_outputs))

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
        size, scene = self._check(scene, size, dtype, samples, uber)
        wanted = _check_outputs(outputs, samples, scene)
        encoding = _check_encoding(scene.output_encoding if encoding is None else encoding)
        srgb8 = encoding == "srgb" and dtype == "uint8"
        if surface_outputs and samples:
            raise RenderError("depth, normal, position and mask are per-sample values that "
                              "cannot be resolved; render them with samples=0")
        # 8-bit sRGB is drawn in float32 and its colour encoded by the GPU pass; the other
        # planes are the linear render's, whatever the encoding.
        plan = OutputPlan.of(wanted, surface=surface_outputs)
        with self.current():
            target = self._draw_planned(scene, size, "float32" if srgb8 else dtype, samples,
                                        uber, plan)
            planes = self.read_plan(target, plan, srgb8)
        frame = (surface_frame if surface_outputs else planned_frame)(
            planes, plan, scene, self.backend)
        return replace(frame, encoding=encoding)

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
        programs, materials, shadow maps) is kept, and view k - 1 is read back while view
        k is drawn (double-buffered targets; pyshade.render.views)."""
        from .views import iter_views

        return iter_views(self, scene, cameras, **kwargs)

    def _draw_planned(self, scene: Scene, size: tuple[int, int], dtype: str, samples: int,
                      uber: bool, plan: OutputPlan, target: PlanTarget | None = None
                      ) -> PlanTarget:
        """Draw a checked, prepared scene into ``target`` (default: the renderer's own for
        ``plan``), resolved with MSAA; the caller reads it back."""
        if plan.data and samples:
            raise RenderError("depth, normal, position, mask and uv are per-sample values "
                              "that cannot be resolved; render them with samples=0")
        if target is None:
            target = self.targets.get(PlanKey(size[0], size[1], dtype, samples,
                                              plan.attachments))
        self._draw(scene, size, target.framebuffer, bool(plan.attachments), uber,
                   outputs=plan.data, readback=plan)
        target.resolve_samples(self.ctx)
        return target

    def read_plan(self, target: PlanTarget, plan: OutputPlan, srgb8: bool
                  ) -> dict[str, npt.NDArray[np.generic]]:
        """Read ``plan``'s planes from a drawn ``target``; with ``srgb8`` the (float) colour
        comes back encoded to 8-bit sRGB on the GPU (pyshade.render.srgb_pass) instead."""
        if not (srgb8 and plan.color):
            return target.read(plan)
        planes = target.read(replace(plan, color=False))
        encoded = self._encode_pass().encode(target.colour_framebuffer(self.ctx))
        planes["color"] = encoded[::-1].copy()
        return planes

    def draw(self, scene: Scene, *, size: tuple[int, int] | None = None,
             dtype: OutputType = "uint8", uber: bool = False, samples: int = 0) -> None:
        """Draw ``scene`` into its render target and wait for the GPU, without readback.

        For timing the GPU work alone (``render`` = ``draw`` + ``read_back``).
        """
        size, scene = self._check(scene, size, dtype, samples, uber)
        with self.current():
            self._draw_planned(scene, size, dtype, samples, uber, _COLOUR_ONLY)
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
        width, height = _check_size(size)
        return self.targets.get(PlanKey(width, height, dtype, samples, ()))

    def _check(self, scene: Scene, size: tuple[int, int] | None, dtype: str, samples: int,
               uber: bool) -> tuple[tuple[int, int], Scene]:
        return _checked(scene, size, dtype, samples, uber, self.max_samples,
                        self._max_block_bytes)

    def _shadow_map(self, index: int, size: tuple[int, int]) -> ShadowTarget:
        if (index, size) not in self._shadow_maps:
            # One map per light: a new size replaces the light's old map, so the maps of
            # every size a light ever had do not pile up on the GPU.
            for stale in [key for key in self._shadow_maps if key[0] == index]:
                self._shadow_maps.discard(stale)
        return self._shadow_maps.use_or_add(
            (index, size), lambda: new_shadow_map(self.ctx, size, self._max_texture))

    def _draw(self, scene: Scene, size: tuple[int, int], fbo: moderngl.Framebuffer,
              surface: bool, uber: bool = False, outputs: tuple[str, ...] = (),
              corner: tuple[int, int] = (0, 0), readback: OutputPlan | None = None) -> None:
        """Draw a checked, prepared scene's frame plan into ``fbo``: with ``surface``, the
        raw surface planes after colour, or with ``outputs`` the data attachments of an
        output plan instead; ``corner``: the lower-left pixel of the tile drawn into (an
        atlas of views, pyshade.render.views)."""
        plan = self.frame_plan(scene, surface=surface, outputs=outputs, readback=readback)
        execute_plan(self, plan, size, fbo, uber, corner)

    def frame_plan(self, scene: Scene, *, surface: bool = False, outputs: tuple[str, ...] = (),
                   readback: OutputPlan | None = None) -> FramePlan:
        """The passes this renderer draws ``scene`` (checked, prepared) in: see
        pyshade.plan.plan_frame."""
        return plan_frame(scene, surface=surface, outputs=outputs, readback=readback,
                          cull_hidden_back_faces=self.cull_hidden_back_faces)


def _check_size(size: tuple[int, int]) -> tuple[int, int]:
    ok = (isinstance(size, tuple | list) and len(size) == 2
          and all(isinstance(v, int | np.integer) and not isinstance(v, bool) for v in size))
    if not ok:
        raise RenderError(f"size must be (width, height) in whole pixels, got {size!r}")
    width, height = int(size[0]), int(size[1])
    if not (1 <= width <= MAX_IMAGE_SIDE and 1 <= height <= MAX_IMAGE_SIDE):
        raise RenderError(f"size {width}x{height} is impossible: each side must be 1.."
                          f"{MAX_IMAGE_SIDE} pixels")
    return (width, height)


def _check_outputs(outputs: tuple[str, ...], samples: int, scene: Scene) -> set[str]:
    if isinstance(outputs, str):
        outputs = (outputs,)
    unknown = [name for name in outputs if name not in OUTPUTS]
    if unknown:
        raise RenderError(f"unknown output {unknown[0]!r}; outputs are "
                          + ", ".join(OUTPUTS))
    wanted = set(outputs)
    if "window_depth" in wanted and samples:
        raise RenderError("window_depth reads the depth buffer, which MSAA keeps per sample; "
                          "render it with samples=0")
    if "alpha" in wanted and scene.background[3] >= 1.0:
        raise RenderError("alpha coverage is read from the colour's alpha, which an opaque "
                          "background (alpha 1) hides; set render.background's alpha below 1")
    return wanted


def planned_frame(planes: dict[str, npt.NDArray[np.generic]], plan: OutputPlan, scene: Scene,
                  backend: str) -> Frame:
    """The Frame of an output plan's read-back planes (pyshade.render.readback.finish_planes):
    every output already in its final form, alpha from the colour's alpha. Without
    colour or alpha asked for, ``color`` is an empty (0, 0, 4) array."""
    color = planes.get("color")
    outputs = {name: planes[name] for name in ("color", *plan.data, "window_depth")
               if name in planes and (name != "color" or plan.color_output)}
    if color is None:
        color = _NO_COLOR
    elif plan.alpha:
        outputs["alpha"] = coverage(color, scene.background[3])
    return Frame(color=color, backend=backend, outputs=outputs,  # type: ignore[arg-type]
                 camera=scene.camera.name)


_NO_COLOR = np.zeros((0, 0, 4), np.uint8)
_NO_COLOR.flags.writeable = False
_COLOUR_ONLY = OutputPlan.of(set())  # draw and read_back: colour alone


def surface_frame(planes: dict[str, npt.NDArray[np.generic]], plan: OutputPlan, scene: Scene,
                  backend: str) -> Frame:
    """The Frame of a surface plan's read-back planes: colour, the raw surface planes
    (position, normal, object id, uv, visibility) and the outputs asked for, derived from
    them on the CPU (pyshade.render.readback.surface_outputs)."""
    position, normal, uv = (planes[name] for name in RAW_SURFACE_PLANES)
    camera = scene.camera
    outputs = surface_outputs(planes, plan, camera.eye, camera.forward(), scene.background[3])
    return Frame(
        color=planes["color"],  # type: ignore[arg-type]
        backend=backend,
        position=position[..., :3].copy(),  # type: ignore[arg-type]
        normal=normal[..., :3].copy(),  # type: ignore[arg-type]
        object_id=object_ids(position),
        uv=uv[..., :2].copy(),  # type: ignore[arg-type]
        visibility=uv[..., 2].copy(),  # type: ignore[arg-type]
        outputs=outputs, camera=camera.name)


def _checked(scene: Scene, size: tuple[int, int] | None, dtype: str, samples: int, uber: bool,
             max_samples: int, max_block_bytes: int) -> tuple[tuple[int, int], Scene]:
    """The size to draw and the prepared scene, once the arguments, the scene's rules and
    the driver's limits (MSAA samples, uniform block bytes) allow them."""
    if dtype not in OUTPUT_TYPES:
        raise RenderError(f"dtype {dtype!r} is not supported; use one of "
                          + ", ".join(repr(t) for t in OUTPUT_TYPES))
    if samples not in MSAA_SAMPLES or samples > max_samples:
        raise RenderError(f"samples={samples!r}: MSAA takes 0, 2, 4 or 8 samples (this "
                          f"driver: at most {max_samples})")
    size = _check_size(size or scene.camera.size)
    scene = scene.prepared()
    if uber:
        _check_uber(scene)
    validate(scene)
    lights = len(scene.directed_lights())
    if lights * LIGHT_DTYPE.itemsize > max_block_bytes:
        most = max_block_bytes // LIGHT_DTYPE.itemsize
        raise RenderError(
            f"the scene has {lights} lights: their uniform block needs "
            f"{lights * LIGHT_DTYPE.itemsize} bytes and this GL driver's hold at most "
            f"{max_block_bytes} ({most} lights of {LIGHT_DTYPE.itemsize} bytes); "
            "use fewer lights (ambient lights do not count: they merge into one term)")
    return size, scene


def _check_encoding(encoding: object) -> Encoding:
    try:
        return check_encoding(encoding)
    except ValueError as exc:
        raise RenderError(str(exc)) from None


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


def release_renderers() -> None:
    """Release every shared renderer's GL objects."""
    for renderer in _renderers.values():
        renderer.release()
    _renderers.clear()


def _as_scene(scene: Any) -> Scene:
    """A Scene, a TOML scene file, or a trimesh.Scene / trimesh.Trimesh."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, str | os.PathLike):
        return load_scene(Path(scene))
    import trimesh

    if isinstance(scene, trimesh.Scene | trimesh.Trimesh):
        from ..scene.from_trimesh import scene_from_trimesh

        return scene_from_trimesh(scene)
    raise RenderError(f"cannot render a {type(scene).__name__}; give a pyshade Scene, a TOML "
                      "scene file, or a trimesh Scene or Trimesh")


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


IMAGE_FORMATS: dict[str, str] = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG"}


def image_format(path: str | Path) -> str:
    """The Pillow format a file name's suffix asks for: PNG, or JPEG for .jpg/.jpeg."""
    suffix = Path(path).suffix.lower()
    if suffix not in IMAGE_FORMATS:
        raise RenderError(f"{path}: cannot write images as {suffix or 'a file without a suffix'!r}"
                          f"; name the file with one of {', '.join(IMAGE_FORMATS)}")
    return IMAGE_FORMATS[suffix]


def save_png(image: npt.NDArray[np.uint8] | npt.NDArray[np.floating[Any]],
             path: str | Path, *, encoding: Encoding | None = "linear") -> Path:
    """Write an (H, W, 4) image atomically (a temporary name, then a rename), as a PNG, or
    as a JPEG (quality 95, alpha dropped) where the name ends in .jpg or .jpeg.

    Float images are linear: clamped to [0, 1], encoded by ``encoding`` and rounded to 8
    bits; 8-bit images are written as they are, ``encoding`` naming what they hold. The
    PNG carries the matching chunk (gAMA 1.0 for linear, sRGB for srgb; None: neither,
    for pictures that are not light, such as heat-maps).
    """
    from ..outputs.encoding import png_colour_chunks, quantize

    path = Path(path)
    file_format = image_format(path)
    array = np.asarray(image)
    if array.ndim != 3 or array.shape[2] not in (3, 4):
        raise RenderError(f"an image to save must be (H, W, 3|4), got shape {array.shape}")
    if array.dtype != np.uint8:
        array = quantize(array, _check_encoding(encoding or "linear"), 8)
    picture = Image.fromarray(cast(npt.NDArray[np.uint8], array))
    info = PngInfo()
    for kind, data in png_colour_chunks(_check_encoding(encoding)) if encoding else ():
        info.add(kind, data)

    def write(stream: io.BufferedWriter) -> None:
        if file_format == "JPEG":  # no alpha and no colour chunks in JPEG
            picture.convert("RGB").save(stream, format="JPEG", quality=95)
        else:
            picture.save(stream, format="PNG", pnginfo=info)

    write_atomically(path, write)
    return path
