"""Many cameras, one scene: frames drawn back to back with their readback pipelined.

What does not depend on the camera is done once per scene and kept: the scene's checks
and preparation, uploaded meshes, compiled programs, packed materials and lights, and the
shadow maps (``Renderer`` redraws a map only when its light or casters change, so a
second camera finds it drawn). Targets are double-buffered: view k is drawn into one,
then view k - 1 is read from the other, so the GPU (or llvmpipe's rasteriser threads)
draws view k while view k - 1 is read back and converted. :func:`save_views` writes each
view's files on background threads while the next views render, as ``render_batch``
does for turntables.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..errors import RenderError
from ..gpu.plan_target import PlanKey, PlanTarget, finish_planes
from ..plan.outputs import OutputPlan
from ..scene import Camera, Scene
from ..scene.model import validate
from .renderer import (
    Frame,
    OutputType,
    Renderer,
    _check_encoding,
    _check_outputs,
    _check_size,
    planned_frame,
)


def iter_views(renderer: Renderer, scene: Scene, cameras: Iterable[Camera] | None = None, *,
               size: tuple[int, int] | None = None, dtype: OutputType = "uint8",
               surface_outputs: bool = False, uber: bool = False, samples: int = 0,
               outputs: tuple[str, ...] = ("color",),
               pipelined: bool = True, atlas: int = 0,
               encoding: str | None = None) -> Iterator[Frame]:
    """Yield ``renderer.render(scene.seen_by(camera), ...)`` for each camera, in order.

    ``cameras`` defaults to ``scene.views()``. ``pipelined=False`` reads each view back
    before drawing the next (the same pixels; for comparison). ``atlas=N`` draws N views
    at a time into the tiles of one target and reads them back together (not for a
    scene with a planar mirror, whose reflection is looked up by window position).
    """
    cameras = scene.views() if cameras is None else tuple(cameras)
    for camera in cameras:
        if not isinstance(camera, Camera):
            raise RenderError(f"cameras must be pyshade Camera objects, got "
                              f"{type(camera).__name__}")
    # The whole scene once, its cameras list with it: each view is checked as
    # scene.seen_by(camera), which drops ``cameras``, so their rules (unique names, a bad
    # one reported as cameras[i]) would not run. The encoding as render checks it: a bogus
    # one is refused, not drawn as linear.
    validate(scene)
    checked = _check_encoding(scene.output_encoding if encoding is None else encoding)
    if surface_outputs or checked == "srgb":
        # The raw surface planes of the twin tests, and sRGB images (their encoding
        # pass): one view after another.
        for camera in cameras:
            yield renderer.render(scene.seen_by(camera), size=size, dtype=dtype,
                                  surface_outputs=surface_outputs, uber=uber,
                                  samples=samples, outputs=outputs, encoding=checked)
        return
    if not cameras:
        return
    # Everything but the camera is checked and prepared once.
    _, prepared = renderer._check(scene.seen_by(cameras[0]), size, dtype, samples, uber)
    plan = OutputPlan.of(_check_outputs(outputs, samples, prepared))
    if atlas > 1:
        if prepared.mirror_index() is not None:
            raise RenderError("a scene with a planar mirror cannot be drawn into an atlas "
                              "(its reflection is looked up by window position); use atlas=0")
        for start in range(0, len(cameras), atlas):
            yield from _atlas_views(renderer, scene, prepared, cameras[start:start + atlas],
                                    size, dtype, samples, uber, plan)
        return
    if not pipelined:
        for camera in cameras:
            seen = replace(prepared, camera=_prepared_camera(camera, scene), cameras=())
            with renderer.current():
                target = renderer._draw_planned(seen, _check_size(size or camera.size), dtype,
                                                samples, uber, plan)
                frame = planned_frame(target.read(plan), plan, seen, renderer.backend)
            yield frame
        return
    yield from _double_buffered(renderer, scene, prepared, cameras, size, dtype, samples, uber,
                                plan)


def _double_buffered(renderer: Renderer, scene: Scene, prepared: Scene,
                     cameras: tuple[Camera, ...], size: tuple[int, int] | None, dtype: str,
                     samples: int, uber: bool, plan: OutputPlan) -> Iterator[Frame]:
    """View k drawn into target k % 2, then view k - 1 read from the other: the GPU (or
    llvmpipe's rasteriser threads) works on view k while view k - 1 is read back. The
    two targets are lent to this generator (given back when it ends), so renders between
    its frames cannot overwrite the view it still has to read."""
    pairs: dict[tuple[int, int], tuple[PlanTarget, PlanTarget]] = {}
    pending: tuple[PlanTarget, Scene] | None = None
    try:
        for index, camera in enumerate(cameras):
            seen = replace(prepared, camera=_prepared_camera(camera, scene), cameras=())
            view_size = _check_size(size or camera.size)
            with renderer.current():
                pair = pairs.get(view_size)
                if pair is None:
                    key = PlanKey(*view_size, dtype, samples, plan.data)
                    pair = pairs[view_size] = (renderer.targets.lend(key),
                                               renderer.targets.lend(key))
                target = renderer._draw_planned(seen, view_size, dtype, samples, uber, plan,
                                                target=pair[index % 2])
                done, pending = pending, (target, seen)
                frame = None if done is None else planned_frame(
                    done[0].read(plan), plan, done[1], renderer.backend)
            if frame is not None:
                yield frame
        if pending is not None:
            with renderer.current():
                frame = planned_frame(pending[0].read(plan), plan, pending[1], renderer.backend)
            yield frame
    finally:
        with renderer.current():
            for pair in pairs.values():
                for owned in pair:
                    renderer.targets.give_back(owned)


def _atlas_views(renderer: Renderer, scene: Scene, prepared: Scene, cameras: tuple[Camera, ...],
                 size: tuple[int, int] | None, dtype: str, samples: int, uber: bool,
                 plan: OutputPlan) -> Iterator[Frame]:
    """Views of one size drawn into the tiles of one target (columns x rows, row 0 at
    the bottom as GL counts), one readback for all, each tile's planes cut out."""
    sizes = {_check_size(size or camera.size) for camera in cameras}
    if len(sizes) > 1:
        raise RenderError("an atlas holds views of one size; give size= or cameras of one "
                          "size")
    width, height = sizes.pop()
    columns = math.ceil(math.sqrt(len(cameras)))
    rows = math.ceil(len(cameras) / columns)
    if plan.data and samples:
        raise RenderError("depth, normal, position, mask and uv are per-sample values "
                          "that cannot be resolved; render them with samples=0")
    seen = []
    with renderer.current():
        target = renderer.targets.get(PlanKey(width * columns, height * rows, dtype, samples,
                                              plan.data))
        for index, camera in enumerate(cameras):
            view = replace(prepared, camera=_prepared_camera(camera, scene), cameras=())
            corner = (width * (index % columns), height * (index // columns))
            renderer._draw(view, (width, height), target.framebuffer, bool(plan.data), uber,
                           outputs=plan.data, corner=corner)
            seen.append((view, corner))
        target.resolve_samples(renderer.ctx)
        for name, framebuffer, attachment, components, gl_dtype in target.planes(plan):
            framebuffer.read_into(target.staging[name], components=components,
                                  attachment=attachment, dtype=gl_dtype)
    for view, (x, y) in seen:
        tile = {name: array[y:y + height, x:x + width] for name, array in target.staging.items()}
        yield planned_frame(finish_planes(tile, plan), plan, view, renderer.backend)


def _prepared_camera(camera: Camera, scene: Scene) -> Camera:
    """The camera as ``render`` would check it: through ``scene.seen_by`` and the scene's
    rules (a bad camera gets the same error as a single render)."""
    validate(scene.seen_by(camera))
    return camera


def save_views(renderer: Renderer, scene: Scene, stem: Callable[[Frame, int], str | Path],
               cameras: Iterable[Camera] | None = None, *, writers: int = 2,
               color_bits: int = 8, **kwargs: Any) -> list[Path]:
    """Render every view and write its outputs (pyshade.outputs.save_outputs) next to
    ``stem(frame, index)`` on ``writers`` background threads; at most ``4 * writers``
    views wait in memory. Returns the written paths in view order."""
    from ..outputs.dataset_files import save_outputs

    pending: list[Future[list[Path]]] = []
    paths: list[Path] = []
    with ThreadPoolExecutor(max_workers=max(writers, 1)) as pool:
        for index, frame in enumerate(iter_views(renderer, scene, cameras, **kwargs)):
            pending.append(pool.submit(save_outputs, frame, stem(frame, index),
                                       color_bits=color_bits))
            while len(pending) >= 4 * max(writers, 1):
                paths += pending.pop(0).result()
        for future in pending:
            paths += future.result()
    return paths
