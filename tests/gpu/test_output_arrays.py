"""A frame's planes are copied into arrays of earlier frames only once nothing refers to
those: kept frames, planes, views and buffers are never overwritten, and a dataset loop
that drops each frame faults no new memory in a view."""

from __future__ import annotations

import resource
from dataclasses import replace

import numpy as np
import pytest

from pyshade.gpu.output_arrays import KEPT, MOST_BYTES, SMALLEST, OutputArrays
from pyshade.plan.outputs import PlanKey
from pyshade.render import Renderer
from pyshade.scene import Camera, load_scene

from ..conftest import SCENES

OUTPUTS = ("color", "depth", "mask", "normal")
SIZE = (160, 120)  # every plane over SMALLEST: 160 * 120 * 4 bytes = 75 KiB


def _cameras(count: int, size: tuple[int, int] = SIZE) -> list[Camera]:
    scene = load_scene(SCENES / "single_directional.toml")
    return [replace(scene.camera, eye=(float(np.sin(a)) * 4.0, 1.5, float(np.cos(a)) * 4.0),
                    name=f"view{i}", size=size)
            for i, a in enumerate(np.linspace(0.0, 2.0, count))]


def _render(renderer: Renderer, camera: Camera) -> dict[str, np.ndarray]:
    scene = load_scene(SCENES / "single_directional.toml")
    return dict(renderer.render(scene.seen_by(camera), outputs=OUTPUTS).outputs)


def test_an_array_is_handed_out_again_only_when_nothing_refers_to_it() -> None:
    arrays = OutputArrays()
    first = arrays.take((256, 256), np.float32)
    assert arrays.take((256, 256), np.float32) is not first  # ``first`` still held here
    first_id = id(first)
    del first
    again = arrays.take((256, 256), np.float32)
    assert id(again) == first_id  # the same array, taken back
    view = again[3:9]
    del again
    # A view holds its base: the array stays out of reuse while the view lives.
    assert arrays.take((256, 256), np.float32).base is not view.base
    buffer = memoryview(view.base)
    del view
    assert id(arrays.take((256, 256), np.float32)) != id(buffer.obj)
    # Another shape or type is another array.
    assert arrays.take((256, 256), np.int32).dtype == np.int32


def test_small_planes_and_more_than_the_bound_are_not_kept() -> None:
    arrays = OutputArrays()
    side = int(np.sqrt(SMALLEST // 4)) - 1
    arrays.take((side, side), np.float32)
    assert arrays.nbytes == 0 and not arrays.held  # the allocator reuses those itself
    big = MOST_BYTES // 4 // 1024 + 1  # rows of 1,024 float32: one more than the bound
    arrays.take((big, 1024), np.float32)
    assert arrays.nbytes == 0
    kept = [arrays.take((256, 256), np.float32) for _ in range(5)]
    assert len(arrays.held[((256, 256), np.dtype(np.float32))]) == 1 + 3  # sentinel, KEPT
    assert len({id(a) for a in kept}) == 5
    arrays.release()
    assert arrays.nbytes == 0 and not arrays.held


@pytest.mark.parametrize("change", ["read-only", "reshaped", "retyped"])
def test_an_array_its_last_holder_changed_is_let_go(change: str) -> None:
    arrays = OutputArrays()
    array = arrays.take((256, 256), np.float32)
    if change == "read-only":
        array.flags.writeable = False
    elif change == "reshaped":
        array.shape = (-1,)
    else:
        array.dtype = np.int32
    changed = id(array)
    del array
    again = arrays.take((256, 256), np.float32)
    assert id(again) != changed
    assert again.flags.writeable and again.shape == (256, 256) and again.dtype == np.float32
    assert len(arrays.held[((256, 256), np.dtype(np.float32))]) == 1 + 1  # the new one
    assert arrays.nbytes == again.nbytes


def test_a_tracer_reading_locals_changes_neither_a_held_nor_a_free_array() -> None:
    # A tracer that reads each frame's locals (a debugger's) adds a reference to whatever
    # array take() is looking at. The free count is the sentinel's, read in the same loop,
    # so it gains that reference too: a count fixed once, without the tracer, would call
    # every free array held (and, fixed under a tracer, a held one free).
    import sys

    def tracer(frame, event, arg):  # type: ignore[no-untyped-def]
        frame.f_locals  # noqa: B018 - read, as a debugger reads them
        return tracer

    arrays = OutputArrays()
    held = arrays.take((256, 256), np.float32)
    dropped = arrays.take((256, 256), np.float32)
    dropped_id = id(dropped)
    del dropped
    sys.settrace(tracer)
    try:
        again = arrays.take((256, 256), np.float32)
    finally:
        sys.settrace(None)
    assert again is not held
    assert id(again) == dropped_id  # the free one, taken back under the tracer


def test_frames_kept_are_never_overwritten(renderer: Renderer) -> None:
    cameras = _cameras(6)
    kept = [_render(renderer, camera) for camera in cameras]
    # Each frame's planes are its own, and hold its own view.
    for name in OUTPUTS:
        assert len({id(planes[name]) for planes in kept}) == len(cameras)
    for planes, camera in zip(kept, cameras, strict=True):
        fresh = _render(renderer, camera)
        for name in OUTPUTS:
            np.testing.assert_array_equal(planes[name], fresh[name], err_msg=name)


def test_a_dropped_frame_lends_its_arrays_to_the_next(renderer: Renderer) -> None:
    cameras = _cameras(4)
    first = _render(renderer, cameras[0])
    ids = {name: id(first[name]) for name in OUTPUTS}
    depth_before = first["depth"].copy()
    held_depth = first["depth"]  # a plane the caller keeps from a dropped frame
    del first
    second = _render(renderer, cameras[1])
    assert id(second["color"]) == ids["color"]  # taken back: nothing referred to it
    assert id(second["depth"]) != ids["depth"]  # still referred to: left alone
    np.testing.assert_array_equal(held_depth, depth_before)
    expected = _render(renderer, cameras[1])
    for name in OUTPUTS:
        np.testing.assert_array_equal(second[name], expected[name], err_msg=name)


@pytest.mark.parametrize("loop", ["render", "iter_views"])
def test_a_dataset_loop_faults_no_new_memory_a_view(renderer: Renderer, loop: str) -> None:
    scene = load_scene(SCENES / "single_directional.toml")
    cameras = _cameras(12, (256, 256))

    def run() -> None:
        if loop == "render":
            for camera in cameras:
                renderer.render(scene.seen_by(camera), outputs=OUTPUTS)
        else:
            for frame in renderer.iter_views(scene, cameras, outputs=OUTPUTS):
                frame.outputs["normal"].sum()

    run()  # warm: targets, programs, the arrays themselves
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    run()
    faults = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before
    # Each view's planes are 256 * 256 * (4 + 4 + 4 + 12) bytes = 384 pages; new arrays
    # faulted in about that many pages a view.
    assert faults < 10 * len(cameras), faults


def test_128_by_128_planes_are_kept_and_handed_out_again(renderer: Renderer) -> None:
    # 128 x 128 colour and depth, 64 KiB each. Left to the allocator, the two planes a
    # dropped frame freed at the top of the heap could go back to the kernel (glibc trims
    # past 128 KiB) and be faulted in again by the next view: 46 to 53 pages a view in a
    # fresh process's Phong render() loop, 0.3 ms of its main thread. (Whether it happens
    # depends on the heap's history, so this holds the rule, not the faults.)
    scene = load_scene(SCENES / "single_directional.toml")
    addresses = set()
    for camera in _cameras(8, (128, 128)):
        frame = renderer.render(scene.seen_by(camera), outputs=("color", "depth"))
        addresses.add(frame.outputs["depth"].__array_interface__["data"][0])
        del frame
    target = renderer.targets.cache[PlanKey(128, 128, "uint8", 0, ("depth",))]
    assert ((128, 128), np.dtype(np.float32)) in target.outputs.held
    assert ((128, 128, 4), np.dtype(np.uint8)) in target.outputs.held
    assert len(addresses) <= KEPT  # the same few arrays, view after view
