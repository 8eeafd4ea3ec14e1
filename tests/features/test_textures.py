"""Textures against their NumPy twin: GL's texel addressing for nearest and bilinear,
the stated tolerance for trilinear level selection, sRGB decoding, and bad input."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.compare import compare_edge_tolerant, dilate, edge_pixels
from pyshade.errors import SceneError
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer
from pyshade.scene import Scene, scene_from_dict

from ..support.twin import twin_image

# Trilinear: GPUs take texture-coordinate derivatives per 2 x 2 quad and approximate
# their lengths, so the chosen level of detail differs a little from the twin's. Stated
# tolerance: within 4/255 on 99 % of the pixels, never more than 12/255, away from the
# pixels next to a texture-coordinate seam (where quads straddle the jump from u = 1 to
# u = 0 differently). Measured: 99.4 % within 4/255, at most 10.5/255 on the sphere;
# at most 3/255 (mean 0.13/255) on a receding checker plane.
TRILINEAR_TOLERANCE = 4 / 255
TRILINEAR_WORST = 12 / 255


def _scene(filter_: str, wrap: str, modulate_specular: bool = False) -> Scene:
    def texture(squares: list[int], scale: list[float]) -> dict[str, object]:
        return {"checker": squares, "filter": filter_, "wrap": wrap, "scale": scale,
                "modulate_specular": modulate_specular,
                "checker_colors": [[1.0, 0.9, 0.8], [0.1, 0.3, 0.6]]}

    return scene_from_dict({
        "camera": {"size": [128, 96], "eye": [0, 1, 3]},
        "lights": [{"type": "directional", "direction": [1, 1, 1]},
                   {"type": "point", "position": [-1, 1, 2], "diffuse": [0.4, 0.4, 0.5]}],
        "objects": [
            {"mesh": "sphere", "transform": {"translate": [-0.9, 0, 0]},
             "material": {"texture": texture([8, 4], [1.3, 1.3])}},
            {"mesh": "torus", "shading": "gouraud",
             "transform": {"translate": [0.9, 0, 0], "rotate": [60, 0, 0]},
             "material": {"texture": texture([16, 4], [1.0, 1.0])}},
            {"mesh": "cube", "shading": "flat", "size": 0.6,
             "transform": {"translate": [0, -0.2, 0.8], "rotate": [20, 30, 0]},
             "material": {"texture": texture([4, 4], [1.5, 1.5])}},
        ]})


@pytest.mark.parametrize("wrap", ["repeat", "clamp", "mirror"])
@pytest.mark.parametrize("filter_", ["nearest", "bilinear", "trilinear"])
def test_phong_texturing_matches_the_twin(renderer: Renderer, filter_: str, wrap: str) -> None:
    scene = _scene(filter_, wrap, modulate_specular=wrap == "mirror")
    frame = renderer.render(scene, surface_outputs=True, dtype="float32")
    assert frame.object_id is not None
    phong = frame.object_id == 1
    expected = twin_image(scene, frame)
    error = np.abs(frame.color.astype(np.float64) - expected)[phong].max(axis=-1)
    if filter_ == "trilinear":
        assert frame.uv is not None
        uv = frame.uv.astype(np.float64)
        jump = np.zeros(phong.shape, bool)
        for axis in (0, 1):
            steps = np.abs(np.diff(uv, axis=axis)).max(axis=-1) > 0.1
            jump |= np.pad(steps, [(0, 1), (0, 0)] if axis == 0 else [(0, 0), (0, 1)])
            jump |= np.pad(steps, [(1, 0), (0, 0)] if axis == 0 else [(0, 0), (1, 0)])
        away = ~dilate(jump)[phong]
        assert away.mean() > 0.5
        assert (error[away] > TRILINEAR_TOLERANCE).mean() <= 0.01
        assert error[away].max() <= TRILINEAR_WORST
    else:
        assert error.max() <= 1e-4, error.max()  # texel for texel, float32 arithmetic


@pytest.mark.parametrize("filter_", ["nearest", "bilinear"])
def test_every_shading_model_textured_matches_the_reference(renderer: Renderer,
                                                            filter_: str) -> None:
    scene = _scene(filter_, "repeat")
    gpu = renderer.render(scene).color
    reference = render_reference(scene)
    expected = to_unorm8(reference.color)
    edges = edge_pixels(reference.object_id, reference.depth, near=scene.camera.near,
                        far=scene.camera.far)
    covered = reference.object_id > 0
    result = compare_edge_tolerant(gpu, expected, edges, covered)
    # A pixel whose texture coordinate falls on a texel boundary may take either texel
    # (nearest) or weight (bilinear) a little differently at a sharp checker edge, float32
    # against float64 coordinates; measured 1 pixel of 8,800 for each.
    allowed = 0.001 * covered.sum()
    assert result.interior_mismatches <= allowed, result.summary()
    assert result.edge_mismatch_fraction <= 0.005


def _plane(texture: dict[str, object]) -> Scene:
    return scene_from_dict({
        "camera": {"size": [16, 16], "eye": [0, 0, 3]},
        "lights": [{"type": "directional", "direction": [0, 0, 1], "specular": 0}],
        "objects": [{"mesh": "plane", "transform": {"rotate": [90, 0, 0]},
                     "material": {"diffuse": 1, "ambient": 0, "specular": 0,
                                  "texture": texture}}]})


def test_srgb_images_are_decoded_to_linear(renderer: Renderer, tmp_path: Path) -> None:
    Image.new("RGB", (4, 4), (128, 128, 128)).save(tmp_path / "grey.png")
    image = str(tmp_path / "grey.png")
    decoded = renderer.render(_plane({"image": image}), dtype="float32").color[8, 8, 0]
    assert decoded == pytest.approx(((128 / 255 + 0.055) / 1.055) ** 2.4, abs=2e-3)  # 0.2158
    raw = renderer.render(_plane({"image": image, "srgb": False}), dtype="float32").color
    assert raw[8, 8, 0] == pytest.approx(128 / 255, abs=2e-3)


def test_texture_bad_input(tmp_path: Path, renderer: Renderer) -> None:
    def scene(texture: object, mesh: str = "sphere") -> None:
        scene_from_dict({"objects": [{"mesh": mesh, "material": {"texture": texture}}]},
                        "t.toml", base_dir=tmp_path)

    with pytest.raises(SceneError, match=r"texture\.image: texture file .* does not exist"):
        scene("missing.png")
    (tmp_path / "broken.png").write_bytes(b"not an image")
    with pytest.raises(SceneError, match="cannot be read as an image"):
        scene("broken.png")
    with pytest.raises(SceneError, match="either image"):
        scene({"image": "a.png", "checker": [2, 2]})
    with pytest.raises(SceneError, match="allowed: nearest, bilinear, trilinear"):
        scene({"checker": [2, 2], "filter": "anisotropic"})
    with pytest.raises(SceneError, match="allowed: repeat, clamp, mirror"):
        scene({"checker": [2, 2], "wrap": "border"})
    with pytest.raises(SceneError, match="GL_MODULATE textures the primary colour"):
        scene_from_dict({"render": {"lighting": "gl21"}, "objects": [
            {"mesh": "cube", "material": {"texture": {"checker": [2, 2],
                                                      "modulate_specular": True}}}]})
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    no_uvs = scene_from_dict({"objects": [{"mesh": "tri.obj", "material": {
        "texture": "checker"}}]}, "t.toml", base_dir=tmp_path)
    from pyshade.errors import MeshError

    with pytest.raises(MeshError, match="no texture coordinates"):
        renderer.render(no_uvs)


def test_untextured_scenes_are_unchanged_by_texturing_code(renderer: Renderer) -> None:
    scene = _scene("bilinear", "repeat")
    plain = replace(scene, objects=tuple(
        replace(o, material=replace(o.material, texture=None)) for o in scene.objects))
    features = [o.material.texture for o in plain.objects]
    assert features == [None, None, None]
    image = renderer.render(plain).color
    reference = to_unorm8(render_reference(plain).color)
    assert np.abs(image.astype(int) - reference.astype(int)).max(axis=-1).mean() < 0.05


def test_texture_coordinates_from_a_mesh_file(tmp_path: Path, renderer: Renderer) -> None:
    # A quad with its own UVs (vt): the left half of the texture on the whole quad.
    (tmp_path / "quad.obj").write_text(
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\n"
        "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n")
    scene = scene_from_dict({
        "camera": {"size": [32, 32], "eye": [0, 0, 2.4], "fov_y": 45},
        "lights": [{"type": "directional", "direction": [0, 0, 1], "specular": 0}],
        "objects": [{"mesh": "quad.obj", "material": {
            "diffuse": 1, "ambient": 0, "specular": 0,
            "texture": {"checker": [2, 1], "filter": "nearest",
                        "checker_colors": [[1, 0, 0], [0, 0, 1]]}}}]}, "q.toml",
        base_dir=tmp_path)
    assert scene.objects[0].mesh.uvs is not None
    image = renderer.render(scene).color
    covered = image[..., 3] > 0
    # u only reaches 0.5: every pixel samples the first (red) square.
    assert covered.sum() > 100 and (image[covered][:, 2] == 0).all()
