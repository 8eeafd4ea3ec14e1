"""Many cameras, one scene: frames drawn back to back, their readback pipelined where the
driver can overlap it.

What does not depend on the camera is done once per scene and kept: the scene's checks
and preparation, uploaded meshes, compiled programs, packed materials and lights, and the
shadow maps (``Renderer`` redraws a map only when its light or casters change, so a
second camera finds it drawn). On a GPU targets are double-buffered: view k is drawn
into one, then view k - 1 is read from the other, so the GPU draws view k while view
k - 1 is read back and converted. On llvmpipe (``Renderer.pipelines_readback`` false) a
read waits for every queued frame, the next one's too, so each view is drawn and read in
turn, which measured faster there. :func:`save_views` writes each view's files on
background threads while the next views render, as ``render_batch`` does for turntables.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

from ..errors import PyshadeError, RenderError
from ..gpu.plan_target import PlanTarget
from ..outputs.encoding import check_encoding
from ..plan import FramePlan, plan_atlas, plan_frame
from ..plan.outputs import OutputPlan, PlanKey
from ..scene import Camera, Scene
from ..scene.checked_parts import RENDERED_PARTS
from ..scene.model import validate, validate_view
from .executor import DrawnFrame
from .frame import Frame
from .renderer import OutputType, Renderer, check_outputs, check_size


def iter_views(renderer: Renderer, scene: Scene, cameras: Iterable[Camera] | None = None, *,
               size: tuple[int, int] | None = None, dtype: OutputType = "uint8",
               surface_outputs: bool = False, uber: bool = False, samples: int = 0,
               outputs: tuple[str, ...] = ("color",),
               pipelined: bool | None = None, atlas: int = 0,
               encoding: str | None = None) -> Iterator[Frame]:
    """Yield ``renderer.render(scene.seen_by(camera), ...)`` for each camera, in order.

    ``cameras`` defaults to ``scene.views()``. ``pipelined``: True draws view k before
    reading view k - 1 from a second target, False reads each view back before drawing
    the next (the same pixels either way); None (the default) pipelines where
    ``renderer.pipelines_readback`` says the driver overlaps the two (a GPU; not
    llvmpipe or softpipe). ``atlas=N`` draws N views at a time into the tiles of one
    target and reads them back together (not for a scene with a planar mirror, whose
    reflection is looked up by window position).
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
    validate(scene, parts=RENDERED_PARTS)
    checked = check_encoding(scene.output_encoding if encoding is None else encoding)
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
    views = _Views(renderer, scene, cameras[0], size, dtype, samples, uber, outputs)
    if atlas > 1:
        for start in range(0, len(cameras), atlas):
            plan = views.atlas(cameras[start:start + atlas])
            with renderer.current():
                frames = renderer.executor.execute(plan, renderer.targets.get(plan.target))
                yield from frames.frames()
        return
    if not (renderer.pipelines_readback if pipelined is None else pipelined):
        yield from _in_turn(renderer, views, cameras)
        return
    yield from _double_buffered(renderer, views, cameras)


class _Views:
    """The views' frame plans: everything but the camera checked and prepared once."""

    def __init__(self, renderer: Renderer, scene: Scene, first: Camera,
                 size: tuple[int, int] | None, dtype: str, samples: int, uber: bool,
                 outputs: tuple[str, ...]) -> None:
        _, self.prepared = renderer.check(scene.seen_by(first), size, dtype, samples, uber)
        self.output = OutputPlan.of(check_outputs(outputs, samples, self.prepared))
        self.scene, self.size, self.dtype = scene, size, dtype
        self.samples, self.uber = samples, uber
        self.cull = renderer.cull_hidden_back_faces
        self.last: FramePlan | None = None

    def seen(self, camera: Camera) -> Scene:
        """The prepared scene seen by ``camera``, checked as ``render`` would check it
        (the rules of ``scene.seen_by(camera)`` that a camera can break: a bad camera
        gets the same error as a single render; the rest passed when iter_views began)."""
        validate_view(self.scene, camera)
        return self.prepared.seen_by(camera)

    def plan(self, camera: Camera) -> FramePlan:
        """The view's plan; what does not depend on the camera is the last view's."""
        output = self.output
        self.last = plan_frame(self.seen(camera), surface=bool(output.attachments),
                               outputs=output.data, readback=output,
                               size=check_size(self.size or camera.size), dtype=self.dtype,
                               samples=self.samples, uber=self.uber,
                               cull_hidden_back_faces=self.cull, again=self.last)
        return self.last

    def atlas(self, cameras: tuple[Camera, ...]) -> FramePlan:
        return plan_atlas([self.seen(camera) for camera in cameras],
                          [check_size(self.size or camera.size) for camera in cameras],
                          outputs=self.output, dtype=self.dtype, samples=self.samples,
                          uber=self.uber, cull_hidden_back_faces=self.cull)


def _in_turn(renderer: Renderer, views: _Views, cameras: tuple[Camera, ...]
             ) -> Iterator[Frame]:
    """Each view read back before the next is drawn, the calling thread's own work for
    the views around it done while the rasteriser draws it: view k - 1 is read, view k
    drawn and handed to the driver (the executor flushes it), then view k - 1's planes
    become its Frame and are yielded (the caller's work on it runs then too) and view
    k + 1 is checked and planned; view k is read when view k + 1 is drawn. A bad camera
    is refused after every view before it has come out. The targets are borrowed from
    the renderer's cache while the generator runs, so a render between two frames draws
    into its own, not into the view not read yet."""
    executor = renderer.executor
    targets: dict[PlanKey, PlanTarget] = {}
    drawn: DrawnFrame | None = None
    # A camera refused, or a view that could not be drawn: raised once the view before
    # it has come out.
    refused: PyshadeError | None = None
    plan: FramePlan | None = views.plan(cameras[0])
    rest = iter(cameras[1:])
    try:
        while True:
            with renderer.current():
                read = None if drawn is None else drawn.read()
                drawn = None
                if plan is not None and refused is None:
                    try:
                        target = targets.get(plan.target)
                        if target is None:
                            target = targets[plan.target] = renderer.targets.borrow(
                                plan.target)
                        drawn = executor.execute(plan, target)  # and flushed
                    except PyshadeError as error:
                        refused = error
            if read is not None:
                yield read.frames()[0]
            if refused is not None:
                raise refused
            if drawn is None:
                return
            camera = next(rest, None)
            try:
                plan = None if camera is None else views.plan(camera)
            except PyshadeError as error:
                refused = error
    finally:
        with renderer.current():
            for owned in targets.values():
                renderer.targets.give_back(owned)


def _double_buffered(renderer: Renderer, views: _Views, cameras: tuple[Camera, ...]
                     ) -> Iterator[Frame]:
    """View k drawn into target k % 2, then view k - 1 read from the other: the GPU works
    on view k while view k - 1 is read back (not llvmpipe, whose read waits for view k
    too: Renderer.pipelines_readback). The two targets are lent to this generator (given
    back when it ends), so renders between its frames cannot overwrite the view it still
    has to read."""
    pairs: dict[PlanKey, tuple[PlanTarget, PlanTarget]] = {}
    pending: DrawnFrame | None = None
    try:
        for index, camera in enumerate(cameras):
            plan = views.plan(camera)
            with renderer.current():
                pair = pairs.get(plan.target)
                if pair is None:
                    pair = pairs[plan.target] = (renderer.targets.lend(plan.target),
                                                 renderer.targets.lend(plan.target))
                # View k goes to the GPU now (execute flushes): it is drawn while view
                # k - 1 is read and view k + 1 prepared.
                done, pending = pending, renderer.executor.execute(plan, pair[index % 2])
                frame = None if done is None else done.frames()[0]
            if frame is not None:
                yield frame
        if pending is not None:
            with renderer.current():
                frame = pending.frames()[0]
            yield frame
    finally:
        with renderer.current():
            for pair in pairs.values():
                for owned in pair:
                    renderer.targets.give_back(owned)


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
