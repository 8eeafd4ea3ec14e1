"""Output encoding: linear or sRGB 8/16-bit images, on the GPU and in the twin, and the PNG
chunks that say which (read back with Pillow and with a chunk parser of our own)."""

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
from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.errors import RenderError, SceneError
from pyshade.outputs import save_outputs
from pyshade.outputs.encoding import encode_srgb, png_chunks, quantize
from pyshade.reference.image import render_reference
from pyshade.reference.lighting import to_unorm8
from pyshade.render import Renderer, save_png
from pyshade.scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    load_scene,
    meshes,
    scene_from_dict,
)

from ..conftest import SCENES
from ..support.reference_check import check_against_reference

ABOVE = Camera(eye=(0.0, 3.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0), fov_y=40,
               size=(32, 32))
DARK = Material(diffuse=(0.0, 0.0, 0.0), ambient=(0.0, 0.0, 0.0), specular=(0.0, 0.0, 0.0))


def _iec(x: float) -> float:
    """IEC 61966-2-1, written out here once more from the standard."""
    return 12.92 * x if x < 0.0031308 else 1.055 * math.pow(x, 1 / 2.4) - 0.055


def _emissive(level: float) -> Scene:
    """A plane filling the view, emission only (no light reaches the equation)."""
    material = replace(DARK, emission=(level, level, level))
    return Scene(camera=ABOVE, objects=(SceneObject(meshes.plane((4.0, 4.0), (2, 2)), material,
                                                    shading="flat"),))


def test_encode_srgb_is_the_iec_function_not_a_power() -> None:
    values = np.array([0.0, 0.001, 0.0031307, 0.0031308, 0.01, 0.18, 0.5, 0.9, 1.0])
    np.testing.assert_allclose(encode_srgb(values), [_iec(v) for v in values], rtol=0,
                               atol=1e-15)
    assert quantize([0.5, 0.5, 0.5], "srgb")[0] == 188
    assert round(0.5 ** (1 / 2.2) * 255) == 186  # a 2.2 power would give this
    assert quantize([0.5], "srgb", 16)[0] == round(_iec(0.5) * 65535)
    # Alpha is coverage: clamped and rounded, never encoded; colour clamped first.
    np.testing.assert_array_equal(quantize([[2.0, -1.0, 0.5, 0.5]], "srgb"), [[255, 0, 188, 128]])
    np.testing.assert_array_equal(quantize([[0.5, 0.5, 0.5, 0.5]], "linear"), [[128] * 4])


def test_glsl_encode_srgb_matches_its_twin(backend: str, rng: np.random.Generator) -> None:
    linear = rng.uniform(0.0, 1.0, size=(3000, 3)).astype(np.float32)
    linear[:6] = np.array([0.0, 1.0, 0.0031308, 0.0031307, 0.5, 1e-7], np.float32)[:, None]
    gpu = run_glsl_function("outputs/encode_srgb.glsl", "encode_srgb", "vec3",
                            {"linear": ("vec3", linear)}, backend=backend)
    np.testing.assert_allclose(gpu, encode_srgb(linear.astype(np.float64)), rtol=0, atol=2e-6)
    np.testing.assert_allclose(gpu[:2], [[0.0] * 3, [1.0] * 3], atol=1e-6)


@pytest.mark.parametrize("samples", [0, 4])
def test_emission_of_half_comes_out_188(renderer: Renderer, samples: int) -> None:
    scene = _emissive(0.5)
    srgb = renderer.render(scene, encoding="srgb", samples=samples)
    assert srgb.encoding == "srgb"
    assert (srgb.color[..., :3] == 188).all() and (srgb.color[..., 3] == 255).all()
    assert (renderer.render(scene, samples=samples).color[..., :3] == 128).all()
    # The scene's own setting, and float output, which stays linear whatever it says.
    scene_srgb = replace(scene, output_encoding="srgb")
    assert (renderer.render(scene_srgb).color[..., :3] == 188).all()
    floats = renderer.render(scene_srgb, dtype="float32").color
    np.testing.assert_allclose(floats[..., :3], 0.5, atol=1e-7)
    # The twin, the same way.
    twin = to_unorm8(render_reference(scene).color, "srgb")
    assert (twin[..., :3] == 188).all()


def test_gpu_encoding_equals_the_twin_function_on_the_gpu_floats(renderer: Renderer) -> None:
    # The pass itself: its 8-bit sRGB against encode_srgb (float64) of the very same
    # float32 image, on a scene with highlights past 1, shadows near 0 and a texture.
    scene = load_scene(SCENES / "showcase.toml").with_size((96, 72))
    floats = renderer.render(scene, dtype="float32").color
    srgb = renderer.render(scene, encoding="srgb").color
    expected = quantize(floats, "srgb")
    difference = np.abs(srgb.astype(int) - expected.astype(int))
    assert difference.max() <= 1
    # Only values within float32 rounding of a level's boundary may round the other way.
    assert (difference > 0).mean() < 0.001
    assert np.abs(srgb.astype(int) - renderer.render(scene).color.astype(int)).max() > 40


@pytest.mark.parametrize("name", ["showcase", "mixed_lights", "gl21_fixed_function"])
def test_srgb_images_match_the_twin(renderer: Renderer, name: str) -> None:
    scene = replace(load_scene(SCENES / f"{name}.toml").with_size((80, 60)),
                    output_encoding="srgb")
    check_against_reference(renderer, scene, f"srgb-{name}")


def test_srgb_texture_grey_128_at_full_light_comes_back_128(renderer: Renderer,
                                                           tmp_path: Path) -> None:
    # The user's story: a grey-128 sRGB texture lit at full intensity is 55 in a linear
    # image (decode(128 / 255) = 0.2158) and 128 again in an sRGB one.
    image = tmp_path / "grey.png"
    Image.new("RGB", (4, 4), (128, 128, 128)).save(image)
    material = replace(DARK, diffuse=(1.0, 1.0, 1.0), ambient=(0.0, 0.0, 0.0),
                       texture=Texture(image=str(image), filter="nearest"))
    light = Light("directional", direction=(0.0, 1.0, 0.0), ambient=(0.0, 0.0, 0.0),
                  diffuse=(1.0, 1.0, 1.0), specular=(0.0, 0.0, 0.0))
    scene = Scene(camera=ABOVE, lights=(light,), objects=(
        SceneObject(meshes.plane((4.0, 4.0), (2, 2)), material, shading="phong"),))
    assert (renderer.render(scene).color[..., :3] == 55).all()
    assert (renderer.render(scene, encoding="srgb").color[..., :3] == 128).all()


def _chunk_types(path: Path) -> dict[bytes, bytes]:
    return dict(png_chunks(path.read_bytes()))


def test_png_chunks_say_the_encoding(tmp_path: Path) -> None:
    image = np.full((4, 5, 4), 128, np.uint8)
    linear = _chunk_types(save_png(image, tmp_path / "linear.png"))
    assert linear[b"gAMA"] == struct.pack(">I", 100000) and b"sRGB" not in linear
    srgb = _chunk_types(save_png(image, tmp_path / "srgb.png", encoding="srgb"))
    assert srgb[b"sRGB"] == b"\x00" and srgb[b"gAMA"] == struct.pack(">I", 45455)
    untagged = _chunk_types(save_png(image, tmp_path / "plain.png", encoding=None))
    assert b"gAMA" not in untagged and b"sRGB" not in untagged
    # The colour chunks come before the image data, where the PNG specification puts them.
    order = [kind for kind, _ in png_chunks((tmp_path / "srgb.png").read_bytes())]
    assert order.index(b"sRGB") < order.index(b"IDAT")
    with Image.open(tmp_path / "linear.png") as picture:
        assert picture.info["gamma"] == 1.0 and "srgb" not in picture.info
    with Image.open(tmp_path / "srgb.png") as picture:
        assert picture.info["srgb"] == 0
        np.testing.assert_array_equal(np.asarray(picture), image)  # bytes written as they are
    # A float image is linear light: save_png encodes it as asked.
    save_png(np.full((2, 2, 4), 0.5, np.float32), tmp_path / "float.png", encoding="srgb")
    with Image.open(tmp_path / "float.png") as picture:
        np.testing.assert_array_equal(np.asarray(picture)[0, 0], [188, 188, 188, 128])


def _read_png16(path: Path) -> tuple[dict[bytes, bytes], np.ndarray]:
    """A 16-bit RGBA PNG, read by hand: chunks, and IDAT's rows (filter type 0)."""
    chunks = png_chunks(path.read_bytes())
    header = dict(chunks)[b"IHDR"]
    width, height, depth, colour_type = struct.unpack(">IIBB", header[:10])
    assert (depth, colour_type) == (16, 6)
    raw = zlib.decompress(b"".join(data for kind, data in chunks if kind == b"IDAT"))
    rows = np.frombuffer(raw, np.uint8).reshape(height, 1 + width * 8)
    assert (rows[:, 0] == 0).all()
    return dict(chunks), rows[:, 1:].copy().view(">u2").reshape(height, width, 4).astype(
        np.uint16)


@pytest.mark.parametrize("encoding", ["linear", "srgb"])
def test_16_bit_png_encoding_and_chunk(renderer: Renderer, tmp_path: Path,
                                       encoding: str) -> None:
    frame = renderer.render(_emissive(0.5), dtype="float32", encoding=encoding)  # type: ignore[arg-type]
    save_outputs(frame, tmp_path / "out", color_bits=16)
    chunks, pixels = _read_png16(tmp_path / "out.png")
    level = round(_iec(0.5) * 65535) if encoding == "srgb" else round(0.5 * 65535)
    assert (pixels[..., :3] == level).all() and (pixels[..., 3] == 65535).all()
    if encoding == "srgb":
        assert chunks[b"sRGB"] == b"\x00"
    else:
        assert chunks[b"gAMA"] == struct.pack(">I", 100000) and b"sRGB" not in chunks
    # 8-bit outputs of the same frame too.
    save_outputs(frame, tmp_path / "eight", color_bits=8)
    with Image.open(tmp_path / "eight.png") as picture:
        assert np.asarray(picture)[5, 5, 0] == (188 if encoding == "srgb" else 128)
        assert ("srgb" in picture.info) == (encoding == "srgb")


def test_scene_files_set_the_encoding_and_are_validated() -> None:
    base = {"objects": [{"mesh": "cube"}]}
    assert scene_from_dict(base).output_encoding == "linear"
    assert scene_from_dict({**base, "render": {"output_encoding": "srgb"}}).output_encoding \
        == "srgb"
    with pytest.raises(SceneError, match=r"render\.output_encoding: unknown value 'sRGB' "
                                         r"\(allowed: linear, srgb\)"):
        scene_from_dict({**base, "render": {"output_encoding": "sRGB"}}, "s.toml")
    with pytest.raises(SceneError, match="did you mean 'output_encoding'"):
        scene_from_dict({**base, "render": {"output_encodng": "srgb"}}, "s.toml")


def test_unknown_encoding_in_code_is_one_clear_error(renderer: Renderer) -> None:
    with pytest.raises(RenderError, match=r"unknown output encoding 'gamma'.*'linear', 'srgb'"):
        renderer.render(_emissive(0.5), encoding="gamma")  # type: ignore[arg-type]
    with pytest.raises(RenderError, match="unknown output encoding"):
        renderer.render(replace(_emissive(0.5), output_encoding="rec709"))  # type: ignore[arg-type]


def test_cli_encoding(tmp_path: Path, backend: str, renderer: Renderer) -> None:
    scene_file = tmp_path / "srgb.toml"
    text = (SCENES / "spot.toml").read_text()
    assert "[render]" not in text
    scene_file.write_text(text + '\n[render]\noutput_encoding = "srgb"\n')
    common = ["--size", "40x30", "--backend", backend]
    assert main(["render", str(scene_file), "-o", str(tmp_path / "a.png"), *common]) == 0
    assert main(["render", str(scene_file), "-o", str(tmp_path / "b.png"), "--encoding",
                 "linear", *common]) == 0
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(tmp_path / "c.png"),
                 "--encoding", "srgb", *common]) == 0
    assert b"sRGB" in _chunk_types(tmp_path / "a.png")
    assert b"sRGB" not in _chunk_types(tmp_path / "b.png")
    scene = load_scene(SCENES / "spot.toml").with_size((40, 30))
    with Image.open(tmp_path / "c.png") as picture:
        np.testing.assert_array_equal(np.asarray(picture),
                                      renderer.render(scene, encoding="srgb").color)
    with Image.open(tmp_path / "b.png") as picture:
        np.testing.assert_array_equal(np.asarray(picture), renderer.render(scene).color)
    # The twin's image (float64, linear) is encoded as it is written.
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(tmp_path / "twin.png"),
                 "--encoding", "srgb", "--reference", "--size", "40x30"]) == 0
    with Image.open(tmp_path / "twin.png") as picture:
        assert picture.info["srgb"] == 0
        twin = np.asarray(picture).astype(int)
    gpu = renderer.render(scene, encoding="srgb").color.astype(int)
    assert (np.abs(twin - gpu).max(axis=-1) <= 1).mean() > 0.97  # edges may differ
    assert main(["turntable", str(SCENES / "spot.toml"), "-o", str(tmp_path / "spin"),
                 "--frames", "2", "--size", "24x16", "--encoding", "srgb",
                 "--backend", backend]) == 0
    assert all(b"sRGB" in _chunk_types(p) for p in (tmp_path / "spin").glob("*.png"))


def test_manifest_jobs_take_an_encoding(tmp_path: Path) -> None:
    from pyshade.batch.jobs import load_manifest, run_batch

    manifest = tmp_path / "jobs.toml"
    spot = SCENES / "spot.toml"
    manifest.write_text(f'[defaults]\nsize = [24, 16]\n\n[[jobs]]\nscene = "{spot}"\n'
                        'output = "out/srgb"\nencoding = "srgb"\n\n'
                        f'[[jobs]]\nscene = "{spot}"\noutput = "out/plain"\n')
    summary = run_batch(load_manifest(manifest), workers=1, progress=False)
    assert summary.rendered == 2 and not summary.failures
    assert b"sRGB" in _chunk_types(tmp_path / "out" / "srgb.png")
    assert _chunk_types(tmp_path / "out" / "plain.png")[b"gAMA"] == struct.pack(">I", 100000)
    manifest.write_text(manifest.read_text().replace('"srgb"', '"gamma22"'))
    with pytest.raises(SceneError, match=r"jobs\[0\]\.encoding: unknown value 'gamma22'"):
        load_manifest(manifest)


def test_speed_accuracy_scores_the_linear_intensities_of_an_srgb_scene(
        renderer: Renderer) -> None:
    # The ideal is linear: an sRGB scene's settings are scored on their linear images.
    from pyshade.trade.measure import reference, score
    from pyshade.trade.setting import Setting

    scene = load_scene(SCENES / "spot.toml").with_size((32, 24))
    ideal = reference(scene)
    linear = score(renderer, scene, Setting(), ideal, ("mean",))
    srgb = score(renderer, replace(scene, output_encoding="srgb"), Setting(), ideal, ("mean",))
    assert srgb == linear


def test_outputs_and_views_keep_the_encoding(renderer: Renderer, tmp_path: Path,
                                             backend: str) -> None:
    # The multi-output path (render_views, as `--outputs` uses it) encodes as render does.
    scene = load_scene(SCENES / "spot.toml").with_size((32, 24))
    single = renderer.render(scene, encoding="srgb").color
    (view,) = renderer.render_views(scene, encoding="srgb").values()
    assert view.encoding == "srgb"
    np.testing.assert_array_equal(view.color, single)
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(tmp_path / "o.png"),
                 "--outputs", "color,depth", "--encoding", "srgb", "--size", "32x24",
                 "--backend", backend]) == 0
    assert b"sRGB" in _chunk_types(tmp_path / "o.png")
    with Image.open(tmp_path / "o.png") as picture:
        np.testing.assert_array_equal(np.asarray(picture), single)
    assert renderer.render(scene, dtype="float32", encoding="srgb").encoding == "srgb"
