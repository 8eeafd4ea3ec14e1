"""Depth, normals, positions, masks, coverage; intrinsics, orthographic and multi-view
cameras; dataset file formats."""

from __future__ import annotations

import math
import struct
import zlib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.cli import main
from pyshade.compare import edge_pixels
from pyshade.errors import RenderError, SceneError
from pyshade.outputs import depth_millimetres, png16_bytes, save_outputs
from pyshade.reference.exact import exact_depth
from pyshade.reference.image import render_reference
from pyshade.render import OUTPUTS, Renderer
from pyshade.scene import (
    Camera,
    Intrinsics,
    Light,
    Material,
    Scene,
    SceneObject,
    Transform,
    load_scene,
    meshes,
    scene_from_dict,
)

from ..conftest import SCENES

ALL = tuple(OUTPUTS)
LIGHT = Light("directional", direction=(0.3, 1.0, 0.6))


def _plane_scene(camera: Camera) -> Scene:
    plane = SceneObject(meshes.plane((40.0, 40.0), (4, 4)), Material(),
                        Transform(translate=(0.0, -1.0, 0.0), rotate=(10.0, 0.0, 5.0)))
    return Scene(camera=camera, lights=(LIGHT,), objects=(plane,))


def test_plane_depth_matches_the_analytic_value(renderer: Renderer) -> None:
    camera = Camera(eye=(0.0, 1.0, 4.0), target=(0.0, -1.0, 0.0), size=(64, 48), fov_y=60)
    scene = _plane_scene(camera)
    frame = renderer.render(scene, outputs=("depth", "mask"))
    depth, covered = frame.outputs["depth"], frame.outputs["mask"] > 0
    analytic = exact_depth(scene)  # ray-plane intersection at every pixel centre
    assert covered.mean() > 0.5 and ((analytic > 0) == covered).mean() > 0.99
    both = covered & (analytic > 0)
    # float32 positions: relative error a few 1e-7, x the depth.
    np.testing.assert_allclose(depth[both], analytic[both], rtol=2e-5)


def test_sphere_depth_within_the_tessellation_bound(renderer: Renderer) -> None:
    longitude, latitude = 128, 64
    sphere = meshes.sphere(1.0, (longitude, latitude))
    scene = Scene(camera=Camera(eye=(0.3, 0.2, 3.0), size=(64, 64), fov_y=45),
                  lights=(LIGHT,), objects=(SceneObject(sphere),))
    frame = renderer.render(scene, outputs=("depth", "normal", "position"))
    analytic = exact_depth(scene)
    # How far the mesh's facets lie inside the unit sphere: 1 - the facet planes' distance.
    p = sphere.positions.astype(np.float64)[sphere.faces]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    keep = np.linalg.norm(n, axis=1) > 0
    plane_distance = np.abs(np.einsum("ij,ij->i", n[keep], p[keep, 0])) / np.linalg.norm(
        n[keep], axis=1)
    sag = 1.0 - plane_distance.min()
    # Along a ray meeting the surface at most 60 degrees from its normal the depth error
    # is at most sag / cos(60) = 2 sag.
    ray = np.asarray(scene.camera.eye) - frame.outputs["position"]
    ray /= np.maximum(np.linalg.norm(ray, axis=-1, keepdims=True), 1e-30)
    facing = np.einsum("hwc,hwc->hw", frame.outputs["normal"], ray) > 0.5
    interior = facing & (analytic > 0)
    error = np.abs(frame.outputs["depth"] - analytic)[interior]
    assert interior.sum() > 500 and error.max() <= 2 * sag + 1e-5, (error.max(), sag)


def test_outputs_against_the_reference_rasteriser(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "interpenetrating.toml")
    frame = renderer.render(scene, outputs=ALL)
    reference = render_reference(scene)
    out = frame.outputs
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far)
    differ = out["mask"] != reference.object_id
    assert not (differ & ~edges).any()
    assert differ.sum() <= 0.005 * (reference.object_id > 0).sum()
    same = ~differ & ~edges & (reference.object_id > 0)
    # Interpolated attributes agree to about a 1/256-pixel step of their gradient (the
    # sub-pixel precision at which Mesa and the reference set up their barycentrics):
    # measured at most 5e-4 for normals, 3e-4 for positions and depths, 1e-5 for window
    # depth on this scene.
    np.testing.assert_allclose(out["normal"][same], reference.normal[same], atol=1e-3)
    np.testing.assert_allclose(out["position"][same], reference.position[same], atol=1e-3)
    np.testing.assert_allclose(out["depth"][same], reference.view_depth[same], atol=1e-3)
    np.testing.assert_allclose(out["window_depth"][same], reference.depth[same], atol=3e-5)


def test_background_values_are_defined(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml")
    frame = renderer.render(scene, outputs=ALL, dtype="float32")
    background = frame.outputs["mask"] == 0
    assert background.any()
    for name, array in frame.outputs.items():
        if array.dtype.kind == "f":
            assert np.isfinite(array).all(), name
    assert (frame.outputs["depth"][background] == 0).all()
    assert (frame.outputs["normal"][background] == 0).all()
    assert (frame.outputs["position"][background] == 0).all()
    assert (frame.outputs["window_depth"][background] == 1).all()
    assert (frame.outputs["alpha"][background] == 0).all()
    assert (frame.outputs["alpha"][~background] == 1).all()


def test_alpha_coverage_is_fractional_with_msaa(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "single_directional.toml")
    alpha = renderer.render(scene, outputs=("alpha",), samples=4).outputs["alpha"]
    partial = (alpha > 0) & (alpha < 1)
    assert partial.sum() > 50 and set(np.unique(np.round(alpha[partial] * 4))) <= {1, 2, 3}


def test_intrinsics_round_trip() -> None:
    camera = Camera(eye=(1.0, 2.0, 3.0), target=(0.2, -0.1, 0.0), up=(0.0, 1.0, 0.2),
                    size=(80, 60), fov_y=50, near=0.2, far=20)
    K = camera.intrinsics_matrix()
    assert K[0, 2] == pytest.approx(39.5) and K[1, 2] == pytest.approx(29.5)
    R, t = camera.opencv_extrinsics()
    again = Camera.from_opencv(K, R, t, (80, 60), near=0.2, far=20)
    np.testing.assert_allclose(again.projection_matrix(), camera.projection_matrix(), atol=1e-12)
    np.testing.assert_allclose(again.view_matrix(), camera.view_matrix(), atol=1e-12)
    R2, t2 = again.opencv_extrinsics()
    np.testing.assert_allclose(R2, R, atol=1e-12)
    np.testing.assert_allclose(t2, t, atol=1e-12)
    np.testing.assert_allclose(again.intrinsics_matrix(), K, atol=1e-12)
    # The same camera at twice the resolution: pixel centres map to pixel centres.
    k2 = Intrinsics(100.0, 90.0, 31.5, 20.25).scaled((64, 48), (128, 96))
    assert (k2.fx, k2.fy, k2.cx, k2.cy) == (200.0, 180.0, 63.5, 41.0)


def test_off_centre_principal_point_lands_where_the_pinhole_projection_says(
        renderer: Renderer) -> None:
    # OpenCV's projection (no distortion): u = fx X/Z + cx, v = fy Y/Z + cy, with the
    # camera's x right, y down, z forward. Small spheres land on those pixels.
    K = np.array([[70.0, 0.0, 20.0], [0.0, 75.0, 41.0], [0.0, 0.0, 1.0]])
    angle = math.radians(20)
    R = np.array([[math.cos(angle), 0.0, -math.sin(angle)], [0.0, 1.0, 0.0],
                  [math.sin(angle), 0.0, math.cos(angle)]])
    t = np.array([0.1, -0.2, 4.0])
    camera = Camera.from_opencv(K, R, t, (96, 64), near=0.1, far=50)
    points = np.array([[0.0, 0.0, 0.0], [0.6, -0.3, 0.2], [-0.5, 0.4, -0.3]])
    objects = tuple(SceneObject(meshes.sphere(0.12, (32, 16)), transform=Transform(
        translate=tuple(p)), name=f"p{i}") for i, p in enumerate(points))  # type: ignore[arg-type]
    scene = Scene(camera=camera, lights=(LIGHT,), objects=objects)
    mask = renderer.render(scene, outputs=("mask",)).outputs["mask"]
    for i, point in enumerate(points):
        X = R @ point + t
        u, v = K[0, 0] * X[0] / X[2] + K[0, 2], K[1, 1] * X[1] / X[2] + K[1, 2]
        rows, cols = np.nonzero(mask == i + 1)
        assert rows.size > 0
        assert abs(cols.mean() - u) < 0.5 and abs(rows.mean() - v) < 0.5, (i, u, v)


def test_orthographic_camera(renderer: Renderer) -> None:
    camera = Camera(eye=(0.0, 0.0, 5.0), projection="orthographic", ortho_height=4.0,
                    size=(64, 64))
    cube = SceneObject(meshes.cube(2.0))
    scene = Scene(camera=camera, lights=(LIGHT,), objects=(cube,))
    frame = renderer.render(scene, outputs=("mask", "depth"))
    mask = frame.outputs["mask"]
    # 2 units of 4 across 64 pixels: 32 pixels wide and high, at the centre.
    assert (mask[:, 32] > 0).sum() == 32 and (mask[32, :] > 0).sum() == 32
    np.testing.assert_allclose(frame.outputs["depth"][mask > 0], 4.0, atol=1e-5)
    np.testing.assert_allclose(exact_depth(scene)[mask > 0], 4.0, atol=1e-9)


MULTI = """
[[cameras]]
name = "front"
eye = [0, 0, 3]
size = [40, 30]
[[cameras]]
name = "side"
eye = [3, 0, 0]
size = [40, 30]
intrinsics = { fx = 50, fy = 50, cx = 19.5, cy = 14.5 }
[[lights]]
type = "directional"
direction = [1, 1, 1]
[[objects]]
mesh = "cube"
"""


def test_several_cameras_in_one_call(renderer: Renderer, tmp_path: Path,
                                     capsys: pytest.CaptureFixture[str], backend: str) -> None:
    path = tmp_path / "multi.toml"
    path.write_text(MULTI)
    scene = load_scene(path)
    assert [c.name for c in scene.views()] == ["front", "side"]
    frames = renderer.render_views(scene, outputs=("color", "mask"))
    assert list(frames) == ["front", "side"] and frames["side"].camera == "side"
    assert main(["render", str(path), "-o", str(tmp_path / "out.png"), "--outputs",
                 "color,mask,depth", "--backend", backend]) == 0
    names = {p.name for p in tmp_path.iterdir()}
    assert {"out.front.png", "out.side.png", "out.front.mask.png", "out.side.depth.png",
            "out.side.depth.npy", "out.front.npz"} <= names


def _read_png16(data: bytes) -> np.ndarray:
    """Decode the 16-bit PNGs png16_bytes writes (filter 0): an independent check."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    position, idat, header = 8, b"", b""
    while position < len(data):
        (length,) = struct.unpack(">I", data[position:position + 4])
        kind = data[position + 4:position + 8]
        body = data[position + 8:position + 8 + length]
        crc = struct.unpack(">I", data[position + 8 + length:position + 12 + length])[0]
        assert zlib.crc32(kind + body) & 0xFFFFFFFF == crc
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
        position += 12 + length
    width, height, bits, colour_type = struct.unpack(">IIBB", header[:10])
    channels = {0: 1, 4: 2, 2: 3, 6: 4}[colour_type]
    assert bits == 16
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(height, -1)
    assert (raw[:, 0] == 0).all()
    return raw[:, 1:].copy().view(">u2").reshape(height, width, channels).astype(np.uint16)


def test_files_follow_the_dataset_conventions(renderer: Renderer, tmp_path: Path) -> None:
    scene = replace(load_scene(SCENES / "interpenetrating.toml"),
                    background=(0.0, 0.0, 0.0, 0.0))
    frame = renderer.render(scene, outputs=ALL, dtype="float32")
    written = save_outputs(frame, tmp_path / "f", color_bits=16)
    names = {p.name for p in written}
    assert {"f.png", "f.depth.png", "f.depth.npy", "f.normal.npy", "f.normal.png",
            "f.mask.png", "f.alpha.png", "f.position.npy", "f.window_depth.npy", "f.uv.npy",
            "f.albedo.npy", "f.npz"} == names
    colour = _read_png16((tmp_path / "f.png").read_bytes())
    np.testing.assert_array_equal(
        colour, np.round(np.clip(frame.color, 0, 1) * 65535).astype(np.uint16))
    with Image.open(tmp_path / "f.depth.png") as image:
        millimetres = np.asarray(image).astype(np.int64)
    expected = np.round(frame.outputs["depth"].astype(np.float64) * 1000)
    np.testing.assert_array_equal(millimetres, expected)
    np.testing.assert_array_equal(np.load(tmp_path / "f.depth.npy"), frame.outputs["depth"])
    with Image.open(tmp_path / "f.mask.png") as image:
        assert image.mode == "L"
        np.testing.assert_array_equal(np.asarray(image), frame.outputs["mask"])
    bundle = np.load(tmp_path / "f.npz")
    assert set(bundle.files) == set(ALL) - {"color"}
    assert not list(tmp_path.glob(".*tmp"))


def test_depth_and_mask_encodings() -> None:
    np.testing.assert_array_equal(depth_millimetres(np.array([0.0, 1.2344, 65.535, 70.0])),
                                  [0, 1234, 65535, 0])
    ids = np.arange(300, dtype=np.int32).reshape(15, 20)
    grey = _read_png16(png16_bytes(ids.astype(np.uint16)))
    np.testing.assert_array_equal(grey[..., 0], ids)


def test_many_objects_get_a_16_bit_mask(tmp_path: Path) -> None:
    from pyshade.render import Frame

    ids = np.arange(1, 401, dtype=np.int32).reshape(20, 20)
    frame = Frame(color=np.zeros((20, 20, 4), np.uint8), backend="-", outputs={"mask": ids})
    save_outputs(frame, tmp_path / "m")
    with Image.open(tmp_path / "m.mask.png") as image:
        assert image.mode.startswith("I")
        np.testing.assert_array_equal(np.asarray(image), ids)


def test_bad_outputs_and_cameras(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml")
    with pytest.raises(RenderError, match=r"unknown output 'segmentation'; outputs are color"):
        renderer.render(scene, outputs=("color", "segmentation"))
    with pytest.raises(RenderError, match="cannot be resolved"):
        renderer.render(scene, outputs=("depth",), samples=4)
    opaque = replace(scene, background=(0.1, 0.1, 0.1, 1.0))
    with pytest.raises(RenderError, match="opaque background"):
        renderer.render(opaque, outputs=("alpha",))
    bad = [
        ({"size": [64, 48], "intrinsics": [50, 50, 80, 20]}, "outside the 64x48 image"),
        ({"size": [64, 48], "intrinsics": [0, 50, 30, 20]}, "must be positive"),
        ({"intrinsics": [50, 50, 30, 20], "fov_y": 40}, "conflicts with intrinsics"),
        ({"projection": "orthographic", "intrinsics": [50, 50, 30, 20]}, "orthographic"),
        ({"intrinsics": {"fx": 50, "fy": 50, "cx": 3}}, "needs fx, fy, cx and cy"),
        ({"projection": "fisheye"}, "allowed: perspective, orthographic"),
    ]
    for camera, fragment in bad:
        with pytest.raises(SceneError, match=fragment):
            scene_from_dict({"camera": camera, "objects": [{"mesh": "cube"}]}, "c.toml")
    with pytest.raises(SceneError, match="used twice"):
        scene_from_dict({"cameras": [{"name": "a"}, {"name": "a", "eye": [1, 0, 3]}],
                         "objects": [{"mesh": "cube"}]})
    with pytest.raises(SceneError, match="either"):
        scene_from_dict({"camera": {}, "cameras": [{}], "objects": [{"mesh": "cube"}]})


def test_camera_inside_the_near_plane_of_an_object(renderer: Renderer) -> None:
    """Documented behaviour: geometry nearer than ``near`` is clipped away, so from inside
    a sphere the camera sees its far inner wall, nothing closer than near."""
    camera = Camera(eye=(0.0, 0.0, 0.0), target=(0.0, 0.0, -1.0), near=0.5, far=10,
                    size=(32, 32))
    sphere = SceneObject(meshes.sphere(2.0, (32, 16)))
    scene = Scene(camera=camera, lights=(LIGHT,), objects=(sphere,), two_sided=True)
    frame = renderer.render(scene, outputs=("depth", "mask"))
    depth = frame.outputs["depth"]
    assert (frame.outputs["mask"] > 0).all()
    assert depth.min() >= 0.5 and depth.max() <= 2.0 + 1e-4
