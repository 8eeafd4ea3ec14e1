"""Many cameras, one scene: every view of render_views / iter_views equals the single
render of its camera, shadow maps are drawn once, files are written for every view."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.batch import turntable
from pyshade.errors import RenderError, SceneError
from pyshade.gpu.context import pipelines_readback
from pyshade.plan.outputs import PlanKey
from pyshade.render import Renderer
from pyshade.render.views import iter_views, save_views
from pyshade.scene import Camera, Scene, load_scene

from ..conftest import SCENES

OUTPUTS = ("color", "depth", "mask", "normal")


def _orbit(scene: Scene, count: int) -> list[Camera]:
    return [replace(s.camera, name=f"view{i}") for i, s in enumerate(turntable(scene, count))]


def _moved_light(scene: Scene) -> Scene:
    """The scene with its first shadow-casting light turned a little."""
    light = next(light for light in scene.lights if light.casts_shadows)
    moved = replace(light, direction=tuple(float(v) + 0.2 for v in light.direction))
    return replace(scene, lights=tuple(moved if x is light else x for x in scene.lights))


def _assert_same(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> None:
    assert set(a) == set(b)
    for name in a:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_every_view_equals_its_single_render_and_shadows_are_drawn_once(
        renderer: Renderer, shading: str) -> None:
    scene = load_scene(SCENES / "shadows.toml").with_size((48, 40))
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    cameras = _orbit(scene, 5)
    casting = sum(light.casts_shadows for light in scene.lights)
    assert casting >= 1
    renderer.render(_moved_light(scene))  # the maps now hold another light's depths
    before = renderer.shadow_passes
    frames = renderer.render_views(scene, cameras, outputs=OUTPUTS)
    assert renderer.shadow_passes - before == casting  # once per light, not per camera
    assert list(frames) == [c.name for c in cameras]
    singles = [renderer.render(scene.seen_by(c), outputs=OUTPUTS) for c in cameras]
    assert renderer.shadow_passes - before == casting  # the lights did not move
    for camera, single in zip(cameras, singles, strict=True):
        assert frames[camera.name].camera == camera.name
        _assert_same(frames[camera.name].outputs, single.outputs)
    # Views differ from each other (the orbit moved), so equality above means something.
    assert not np.array_equal(frames["view0"].outputs["color"], frames["view1"].outputs["color"])


def test_a_moved_light_redraws_its_shadow_map(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "shadows.toml").with_size((32, 24))
    renderer.render(scene)
    before = renderer.shadow_passes
    renderer.render(scene)
    assert renderer.shadow_passes == before
    lit = _moved_light(scene)
    image = renderer.render(lit).color
    assert renderer.shadow_passes == before + 1
    fresh = Renderer(renderer.backend)  # nothing cached: the same pixels
    try:
        np.testing.assert_array_equal(fresh.render(lit).color, image)
    finally:
        fresh.release()


def test_pipelined_and_plain_readback_agree(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "textured.toml").with_size((40, 32))
    cameras = _orbit(scene, 4)
    outputs = ("color", "depth", "uv", "window_depth")
    pipelined = list(iter_views(renderer, scene, cameras, outputs=outputs, pipelined=True))
    plain = list(iter_views(renderer, scene, cameras, outputs=outputs, pipelined=False))
    assert [f.camera for f in pipelined] == [c.name for c in cameras]
    for a, b in zip(pipelined, plain, strict=True):
        _assert_same(a.outputs, b.outputs)
    # Each frame owns its arrays: a later view does not overwrite an earlier one.
    assert not np.array_equal(pipelined[0].outputs["depth"], pipelined[1].outputs["depth"])


def test_pipelines_readback_names_the_cpu_rasterisers() -> None:
    assert not pipelines_readback("llvmpipe (LLVM 15.0.6, 256 bits)")
    assert not pipelines_readback("softpipe")
    assert pipelines_readback("NVIDIA GeForce RTX 4090/PCIe/SSE2")
    assert pipelines_readback("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6, DRM 3.52)")


@pytest.mark.parametrize("pipelines", [False, True])
def test_iter_views_double_buffers_only_where_the_driver_overlaps_readback(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch, pipelines: bool) -> None:
    # llvmpipe (both backends here) says no: its read of view k - 1 would wait for view k.
    assert renderer.pipelines_readback is False
    scene = load_scene(SCENES / "spot.toml").with_size((24, 16))
    cameras = _orbit(scene, 3)
    lent: list[object] = []
    lend = renderer.targets.lend
    monkeypatch.setattr(renderer.targets, "lend", lambda key: lent.append(key) or lend(key))
    monkeypatch.setattr(renderer, "pipelines_readback", pipelines)
    default = list(iter_views(renderer, scene, cameras, outputs=("color", "depth")))
    assert len(lent) == (2 if pipelines else 0)  # two targets, drawn and read in turn
    plain = list(iter_views(renderer, scene, cameras, outputs=("color", "depth"),
                            pipelined=False))
    for a, b in zip(default, plain, strict=True):
        _assert_same(a.outputs, b.outputs)


def test_views_of_different_sizes_and_the_scene_cameras(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml")
    small = replace(scene.camera, name="small", size=(24, 16))
    large = replace(scene.camera, name="large", size=(40, 30), eye=(1.0, 2.0, 5.0))
    frames = list(renderer.iter_views(scene, [small, large, small], outputs=("color", "mask")))
    assert [f.outputs["color"].shape for f in frames] == [(16, 24, 4), (30, 40, 4), (16, 24, 4)]
    _assert_same(frames[0].outputs, frames[2].outputs)
    _assert_same(frames[1].outputs,
                 renderer.render(scene.seen_by(large), outputs=("color", "mask")).outputs)
    with_cameras = replace(scene, cameras=(large,))
    assert list(renderer.render_views(with_cameras)) == [scene.camera.name, "large"]


def test_save_views_writes_every_view(renderer: Renderer, tmp_path: Path) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((24, 16))
    cameras = _orbit(scene, 6)
    paths = save_views(renderer, scene, lambda frame, i: tmp_path / f"v{i:02d}", cameras,
                       outputs=("color", "depth"), writers=2)
    assert len(paths) == 6 * 4  # png, depth png, depth npy, npz
    assert sorted(p.name for p in tmp_path.glob("v*.png") if ".depth" not in p.name) == \
        [f"v{i:02d}.png" for i in range(6)]
    depth = np.load(tmp_path / "v03.depth.npy")
    np.testing.assert_array_equal(
        depth, renderer.render(scene.seen_by(cameras[3]), outputs=("depth",)).outputs["depth"])


def test_bad_cameras_get_one_clear_error(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((16, 16))
    with pytest.raises(RenderError, match="Camera objects"):
        list(renderer.iter_views(scene, ["front"]))  # type: ignore[list-item]
    twice = [scene.camera, replace(scene.camera, eye=(0.0, 1.0, 4.0))]
    with pytest.raises(RenderError, match="named"):
        renderer.render_views(scene, twice)
    assert list(renderer.iter_views(scene, [])) == []


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_atlas_views_equal_their_single_renders(renderer: Renderer, shading: str) -> None:
    scene = load_scene(SCENES / "shadows.toml").with_size((40, 32))
    scene = replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))
    cameras = _orbit(scene, 7)  # 4 to an atlas: 2 x 2 tiles, then 3 views in 2 x 2
    frames = list(renderer.iter_views(scene, cameras, outputs=(*OUTPUTS, "window_depth"),
                                      atlas=4))
    assert [f.camera for f in frames] == [c.name for c in cameras]
    for camera, frame in zip(cameras, frames, strict=True):
        single = renderer.render(scene.seen_by(camera), outputs=(*OUTPUTS, "window_depth"))
        # Coverage and 8-bit colour are the same; attributes interpolated from window
        # coordinates offset by the tile's corner round differently in float32.
        for name in ("color", "mask"):
            np.testing.assert_array_equal(frame.outputs[name], single.outputs[name], name)
        # (measured: depth 3e-6, normals 1.5e-5 at most).
        for name, atol in (("depth", 1e-5), ("normal", 5e-5), ("window_depth", 1e-6)):
            np.testing.assert_allclose(frame.outputs[name], single.outputs[name], atol=atol,
                                       err_msg=name)


def test_atlas_refuses_what_it_cannot_hold(renderer: Renderer) -> None:
    mirror = load_scene(SCENES / "mirror.toml").with_size((16, 16))
    with pytest.raises(RenderError, match="planar mirror"):
        list(renderer.iter_views(mirror, _orbit(mirror, 2), atlas=2))
    scene = load_scene(SCENES / "spot.toml")
    mixed = [replace(scene.camera, size=(16, 16)), replace(scene.camera, size=(24, 16))]
    with pytest.raises(RenderError, match="one size"):
        list(renderer.iter_views(scene, mixed, atlas=2))


def test_renders_between_frames_do_not_disturb_the_pipeline(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((32, 24))
    cameras = _orbit(scene, 5)
    outputs = ("color", "depth")
    expected = [renderer.render(scene.seen_by(c), outputs=outputs).outputs for c in cameras]
    other = scene.seen_by(replace(cameras[2], eye=(0.5, 3.0, 2.0)))
    held = renderer.live_objects()
    views = renderer.iter_views(scene, cameras, outputs=outputs)
    for frame, want in zip(views, expected, strict=True):
        # The same size and outputs as the views: a render while a view is still pending.
        renderer.render(other, outputs=outputs)
        _assert_same(frame.outputs, want)
    assert renderer.live_objects() == held  # the pipeline's own targets are released


def test_srgb_views_are_encoded_like_single_srgb_renders(renderer: Renderer) -> None:
    """An sRGB scene's views come back encoded (8-bit) or labelled (float), each equal to
    the single render of its camera, and differ from the linear views."""
    scene = load_scene(SCENES / "showcase.toml").with_size((40, 32))
    srgb = replace(scene, output_encoding="srgb")
    cameras = _orbit(scene, 3)
    frames = renderer.render_views(srgb, cameras, outputs=("color", "depth"))
    linear = renderer.render_views(scene, cameras, outputs=("color", "depth"))
    for camera in cameras:
        single = renderer.render(srgb.seen_by(camera), outputs=("color", "depth"))
        assert frames[camera.name].encoding == "srgb"
        _assert_same(frames[camera.name].outputs, single.outputs)
        assert not np.array_equal(frames[camera.name].color, linear[camera.name].color)
        np.testing.assert_array_equal(frames[camera.name].outputs["depth"],
                                      linear[camera.name].outputs["depth"])
    floats = renderer.render_views(srgb, cameras, dtype="float32")
    for camera in cameras:
        assert floats[camera.name].encoding == "srgb"  # saved encoded; the floats linear
        single = renderer.render(scene.seen_by(camera), dtype="float32")
        np.testing.assert_array_equal(floats[camera.name].color, single.color)


def test_the_whole_scene_is_checked_before_its_views(renderer: Renderer, tmp_path: Path) -> None:
    """The scene's own cameras are held to their rules as render holds them (each view is
    drawn as scene.seen_by(camera), which drops them); a bogus encoding is refused."""
    scene = load_scene(SCENES / "spot.toml").with_size((16, 16))
    wide = replace(scene, cameras=(replace(scene.camera, name="wide", fov_y=200.0),))
    with pytest.raises(SceneError) as info:
        list(renderer.iter_views(wide))
    assert info.value.key == "cameras[1].fov_y"
    twice = replace(scene, cameras=(scene.camera,))
    with pytest.raises(SceneError) as info:
        save_views(renderer, twice, lambda frame, i: tmp_path / f"v{i}")
    assert info.value.key == "cameras[1].name" and "used twice" in info.value.problem
    assert not list(tmp_path.iterdir())
    bogus = replace(scene, output_encoding="bogus")  # checked when rendering, as render does
    with pytest.raises(RenderError, match="bogus"):
        list(renderer.iter_views(bogus))
    with pytest.raises(RenderError, match="bogus"):
        list(renderer.iter_views(scene, encoding="bogus"))  # type: ignore[arg-type]


def test_one_view_at_a_time_plans_the_next_while_a_view_is_drawn(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    # The calling thread's work is done while the rasteriser draws: view k - 1 comes out
    # and view k + 1 is planned after view k is drawn and before it is read; each view
    # is still read before the next is drawn.
    from pyshade.render import executor, views

    scene = load_scene(SCENES / "spot.toml").with_size((24, 16))
    cameras = _orbit(scene, 4)
    events: list[str] = []
    execute, read = renderer.executor.execute, executor.DrawnFrame.read
    plan = views._Views.plan
    monkeypatch.setattr(renderer.executor, "execute", lambda p, t: (
        events.append("draw " + p.views[0].scene.camera.name), execute(p, t))[1])
    monkeypatch.setattr(executor.DrawnFrame, "read", lambda self: (
        events.append("read " + self.plan.views[0].scene.camera.name), read(self))[1])
    monkeypatch.setattr(views._Views, "plan", lambda self, camera: (
        events.append("plan " + camera.name), plan(self, camera))[1])
    for frame in iter_views(renderer, scene, cameras, outputs=("color", "depth"),
                            pipelined=False):
        events.append("out " + frame.camera)
    assert events == [
        "plan view0", "draw view0", "plan view1",
        "read view0", "draw view1", "out view0", "plan view2",
        "read view1", "draw view2", "out view1", "plan view3",
        "read view2", "draw view3", "out view2",
        "read view3", "out view3"]


def test_a_render_between_two_views_leaves_the_view_in_flight_alone(
        renderer: Renderer) -> None:
    # View k is drawn, not read, while view k - 1 is with the caller: a render then
    # (same size and outputs, so the same kind of target) draws into a target of its
    # own, and the views still equal their single renders.
    scene = load_scene(SCENES / "spot.toml").with_size((24, 16))
    other = load_scene(SCENES / "textured.toml").with_size((24, 16))
    cameras = _orbit(scene, 3)
    outputs = ("color", "depth")
    frames, between = [], []
    for frame in iter_views(renderer, scene, cameras, outputs=outputs, pipelined=False):
        frames.append(frame)
        between.append(renderer.render(other, outputs=outputs))
    for camera, frame in zip(cameras, frames, strict=True):
        _assert_same(frame.outputs, renderer.render(scene.seen_by(camera),
                                                    outputs=outputs).outputs)
    for frame in between:
        _assert_same(frame.outputs, between[0].outputs)
    assert not np.array_equal(frames[0].outputs["color"], between[0].outputs["color"])


def test_a_frame_goes_to_the_driver_before_execute_returns(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    # llvmpipe rasterises a binned frame only once it is flushed: each frame is flushed
    # once, when it is drawn, so the rasteriser works while the caller goes on.
    scene = load_scene(SCENES / "spot.toml").with_size((24, 16))
    assert renderer.executor.gl_flush is not None  # EGL and OSMesa both give glFlush
    flushed: list[int] = []
    monkeypatch.setattr(renderer.executor, "gl_flush", lambda: flushed.append(1))
    renderer.render(scene)
    assert flushed == [1]
    list(iter_views(renderer, scene, _orbit(scene, 3), pipelined=False))
    assert flushed == [1] * 4


def test_a_view_that_cannot_be_drawn_is_refused_after_the_one_before(
        renderer: Renderer, monkeypatch: pytest.MonkeyPatch) -> None:
    # View k - 1 is read when view k is drawn: when view k's target cannot be made, view
    # k - 1 still comes out before the error.
    scene = load_scene(SCENES / "spot.toml")
    small = replace(scene.camera, name="small", size=(24, 16))
    large = replace(scene.camera, name="large", size=(40, 30))
    borrow = renderer.targets.borrow

    def refuse_large(key: PlanKey) -> object:
        if key.width == 40:
            raise RenderError("could not allocate a 40x30 render target (test)")
        return borrow(key)

    monkeypatch.setattr(renderer.targets, "borrow", refuse_large)
    seen = []
    with pytest.raises(RenderError, match="could not allocate a 40x30"):
        for frame in iter_views(renderer, scene, [small, small, large, small],
                                pipelined=False):
            seen.append(frame.camera)
    assert seen == ["small", "small"]
    assert len(renderer.targets.lent) == 0  # the borrowed target went back
