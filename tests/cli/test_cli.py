"""The command line: renders a PNG, reports errors in one line, writes nothing on error."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.cli import main

from ..conftest import SCENES


def test_render_writes_png_of_requested_size(tmp_path: Path, backend: str,
                                             capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "nested" / "out.png"
    code = main(["render", str(SCENES / "showcase.toml"), "-o", str(out), "--size", "80x60",
                 "--backend", backend])
    assert code == 0
    assert f"wrote {out} (80x60, {backend}" in capsys.readouterr().out
    image = np.asarray(Image.open(out))
    assert image.shape == (60, 80, 4) and image[..., :3].max() > 0
    assert [p.name for p in out.parent.iterdir()] == ["out.png"]  # no temporary left


def test_bad_scene_is_one_line_and_nothing_is_written(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    scene = tmp_path / "bad.toml"
    scene.write_text('[[objects]]\nmesh = "sphere"\nshading = "toon"\n')
    out = tmp_path / "out.png"
    assert main(["render", str(scene), "-o", str(out)]) == 2
    error = capsys.readouterr().err
    assert error.startswith("pyshade: error: ") and error.count("\n") == 1
    assert "objects[0].shading" in error and "toon" in error
    assert not out.exists() and list(tmp_path.iterdir()) == [scene]


def test_bad_size_argument(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["render", "x.toml", "-o", "y.png", "--size", "big"])
    assert "WIDTHxHEIGHT" in capsys.readouterr().err


def test_module_entry_point_runs(tmp_path: Path) -> None:
    out = tmp_path / "m.png"
    result = subprocess.run(
        [sys.executable, "-m", "pyshade", "render", str(SCENES / "spot.toml"), "-o", str(out)],
        capture_output=True, text=True, check=False,
    )
    assert result.returncode == 0, result.stderr
    assert out.is_file()


def test_compare_equal_and_different_pngs(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                          backend: str) -> None:
    gpu, ref, other = tmp_path / "gpu.png", tmp_path / "ref.png", tmp_path / "other.png"
    scene = str(SCENES / "single_directional.toml")
    assert main(["render", scene, "-o", str(gpu), "--backend", backend]) == 0
    assert main(["render", scene, "-o", str(ref), "--reference"]) == 0
    assert "NumPy reference" in capsys.readouterr().out
    # GPU vs the twin's whole image: within 1 level but for a few silhouette pixels,
    # which a one-pixel position tolerance forgives.
    assert main(["compare", str(gpu), str(ref), "--position-tolerance", "1"]) == 0
    assert "0 of" in capsys.readouterr().out
    assert main(["render", str(SCENES / "spot.toml"), "-o", str(other)]) == 0
    assert main(["compare", str(gpu), str(other)]) == 1
    out = capsys.readouterr().out
    assert "differ by more than 1" in out and (tmp_path / "gpu-diff.png").is_file()


def test_compare_reports_unreadable_and_mismatched_sizes(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    small, big, junk = tmp_path / "s.png", tmp_path / "b.png", tmp_path / "junk.png"
    Image.new("RGBA", (4, 4)).save(small)
    Image.new("RGBA", (8, 4)).save(big)
    junk.write_bytes(b"not a png")
    assert main(["compare", str(small), str(big)]) == 2
    assert "8x4" in capsys.readouterr().err
    assert main(["compare", str(junk), str(small)]) == 2
    assert "cannot be read as an image" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["shading-comparison", "twin-heatmaps"])
def test_figures(tmp_path: Path, name: str, backend: str) -> None:
    out = tmp_path / f"{name}.png"
    assert main(["figure", name, "-o", str(out), "--size", "64x48", "--backend", backend]) == 0
    image = np.asarray(Image.open(out))
    assert image.shape[0] >= 2 * 48 if name == "shading-comparison" else image.shape[0] >= 48


def test_version_prints_the_package_version(capsys: pytest.CaptureFixture[str]) -> None:
    import pyshade

    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"pyshade {pyshade.__version__}"


def test_explain_without_output_prints_the_variants_and_writes_nothing(
        tmp_path: Path, backend: str, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    code = main(["render", str(SCENES / "showcase.toml"), "--explain", "--backend", backend])
    assert code == 0
    out = capsys.readouterr().out
    assert "phong_shading" in out and "wrote" not in out
    # Then the passes, as the frame plan lists them.
    assert out.split("frame plan:\n", 1)[1].splitlines() == [
        "  main: floor, red plastic sphere, gold torus, blue cube", "  readback: color"]
    assert list(tmp_path.iterdir()) == []
    # Without --explain, -o is still needed: one line, exit 2.
    assert main(["render", str(SCENES / "showcase.toml")]) == 2
    assert "-o/--output" in capsys.readouterr().err


def test_explain_lists_the_shadow_and_mirror_passes_before_the_main_pass(
        tmp_path: Path, backend: str, capsys: pytest.CaptureFixture[str]) -> None:
    scene = tmp_path / "mirror_shadow.toml"
    scene.write_text((SCENES / "mirror.toml").read_text().replace(
        "[[lights]]", "[[lights]]\ncasts_shadows = true", 1))
    assert main(["render", str(scene), "--explain", "--backend", backend]) == 0
    passes = capsys.readouterr().out.split("frame plan:\n", 1)[1].splitlines()
    assert [line.split(":")[0].strip() for line in passes] == [
        "shadow", "mirror", "main", "readback"]


def test_output_format_follows_the_suffix(tmp_path: Path, backend: str,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    scene = str(SCENES / "showcase.toml")
    jpeg = tmp_path / "out.jpg"
    assert main(["render", scene, "-o", str(jpeg), "--size", "48x32", "--backend", backend]) == 0
    with Image.open(jpeg) as picture:
        assert picture.format == "JPEG" and picture.size == (48, 32)
        assert picture.mode == "RGB"
    png = tmp_path / "out.png"
    assert main(["render", scene, "-o", str(png), "--size", "48x32", "--backend", backend]) == 0
    with Image.open(png) as picture:
        assert picture.format == "PNG"
        reference = np.asarray(picture.convert("RGB"), np.float64)
    with Image.open(jpeg) as picture:
        lossy = np.asarray(picture, np.float64)
    assert np.abs(lossy - reference).mean() < 8  # the same picture, JPEG-compressed
    capsys.readouterr()
    bad = tmp_path / "out.tga"
    assert main(["render", scene, "-o", str(bad), "--backend", backend]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and ".tga" in error and ".png, .jpg, .jpeg" in error
    assert not bad.exists()
