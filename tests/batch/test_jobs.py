"""Batch rendering from manifests: local worker processes and Dask, resume after a kill,
retries, failures reported while the rest finishes, rescheduling when a worker dies."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.batch import turntable
from pyshade.batch.jobs import load_manifest, run_batch
from pyshade.batch.jobs.job import Job
from pyshade.cli import main
from pyshade.errors import SceneError
from pyshade.outputs import save_outputs
from pyshade.render import OUTPUTS, Renderer
from pyshade.scene import load_scene

from ..conftest import ROOT, SCENES

MANIFEST = f"""
[defaults]
outputs = ["color", "mask"]
size = [48, 32]

[[jobs]]
scene = "{SCENES / 'spot.toml'}"
output = "out/spot"

[[jobs]]
name = "spin"
scene = "{SCENES / 'materials.toml'}"
output = "out/materials"
turntable = 6
"""


def _manifest(tmp_path: Path, text: str = MANIFEST, name: str = "manifest.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _expected(renderer: Renderer, frame: int | None) -> np.ndarray:
    if frame is None:
        return renderer.render(load_scene(SCENES / "spot.toml").with_size((48, 32))).color
    scene = load_scene(SCENES / "materials.toml").with_size((48, 32))
    return renderer.render(list(turntable(scene, 6))[frame]).color


def _check_outputs(renderer: Renderer, tmp_path: Path) -> None:
    np.testing.assert_array_equal(np.asarray(Image.open(tmp_path / "out/spot.png")),
                                  _expected(renderer, None))
    for frame in (0, 3, 5):
        png = tmp_path / f"out/materials/frame_{frame:05d}.png"
        np.testing.assert_array_equal(np.asarray(Image.open(png)), _expected(renderer, frame))
        assert (tmp_path / f"out/materials/frame_{frame:05d}.mask.png").is_file()


def test_manifest_expands_jobs(tmp_path: Path) -> None:
    jobs = load_manifest(_manifest(tmp_path))
    assert [job.id for job in jobs] == ["jobs[0]"] + [f"spin#{i}" for i in range(6)]
    assert jobs[1].turntable == (0, 6) and jobs[1].stem == tmp_path / "out/materials/frame_00000"
    assert {p.name for p in jobs[0].files()} == {"spot.png", "spot.mask.png", "spot.npz"}
    lines = [json.dumps({"scene": str(SCENES / "spot.toml"), "output": f"o{i}",
                         "camera": {"eye": [0, 1, 3 + i]}}) for i in range(3)]
    jsonl = load_manifest(_manifest(tmp_path, "\n".join(lines) + "\n", "m.jsonl"))
    assert len(jsonl) == 3 and dict(jsonl[2].camera)["eye"] == (0, 1, 5)


@pytest.mark.parametrize(("text", "fragment"), [
    ("[[jobs]]\nscene = 's.toml'\n", "jobs[0].output: is missing"),
    ("[[jobs]]\nscene = 's.toml'\noutput = 'o'\noutputs = ['rgb']\n", "unknown output 'rgb'"),
    ("[[jobs]]\nscene = 's.toml'\noutput = 'o'\nsize = [0, 4]\n", "[width, height]"),
    ("[[jobs]]\nscene = 's.toml'\noutput = 'o'\nturntable = -2\n", "positive frame count"),
    ("[[jobs]]\nscene = 's.toml'\noutput = 'o'\nshader = 1\n", "jobs[0].shader: unknown key"),
    ("[[jobs]]\nname = 'a'\nscene = 's'\noutput = 'o'\n[[jobs]]\nname = 'a'\nscene = 's'\n"
     "output = 'p'\n", "two jobs have this name"),
    ("[render]\n", "unknown key"),
    ("[[jobs]\n", "not valid TOML"),
    ("", "no jobs"),
])
def test_bad_manifests(tmp_path: Path, text: str, fragment: str) -> None:
    with pytest.raises(SceneError) as info:
        load_manifest(_manifest(tmp_path, text))
    assert fragment in str(info.value) and "manifest.toml" in str(info.value)


def test_bad_jsonl_line(tmp_path: Path) -> None:
    with pytest.raises(SceneError, match="line 2: is not valid JSON"):
        load_manifest(_manifest(tmp_path, '{"scene": "a", "output": "b"}\n{oops\n', "m.jsonl"))


def test_local_pool_renders_what_single_renders_give(tmp_path: Path, renderer: Renderer) -> None:
    summary = run_batch(load_manifest(_manifest(tmp_path)), workers=2, progress=False)
    assert summary.rendered == 7 and not summary.failures and len(summary.workers) >= 1
    _check_outputs(renderer, tmp_path)
    again = run_batch(load_manifest(_manifest(tmp_path)), workers=2, progress=False)
    assert again.rendered == 0 and again.skipped == 7  # finished outputs are skipped


def test_dask_local_cluster_renders_the_same(tmp_path: Path, renderer: Renderer) -> None:
    pytest.importorskip("dask.distributed")
    summary = run_batch(load_manifest(_manifest(tmp_path)), workers=2, dask=True,
                        progress=False)
    assert summary.rendered == 7 and not summary.failures
    assert len(summary.workers) == 2  # two worker processes, each with its own context
    _check_outputs(renderer, tmp_path)


def test_a_broken_job_is_reported_while_the_others_finish(tmp_path: Path,
                                                          capsys: pytest.CaptureFixture[str]
                                                          ) -> None:
    text = MANIFEST + f"\n[[jobs]]\nname = 'broken'\nscene = '{tmp_path / 'gone.toml'}'\n" \
                      "output = 'out/broken'\n"
    path = _manifest(tmp_path, text)
    assert main(["batch", str(path), "--workers", "2", "--retries", "1"]) == 1
    out = capsys.readouterr().out
    # A missing scene is bad input: reported at once, never retried.
    assert "7 frames rendered" in out and "1 failed" in out and "0 retries" in out
    assert "failed broken: SceneError" in out and "gone.toml" in out
    assert (tmp_path / "out/materials/frame_00005.png").is_file()
    assert not (tmp_path / "out/broken.png").exists()


def test_a_worker_that_dies_has_its_job_rescheduled(tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch,
                                                    renderer: Renderer) -> None:
    from ..support.batch_helpers import crash_once

    monkeypatch.setenv("PYSHADE_TEST_CRASH_JOB", "spin#2")
    monkeypatch.setenv("PYSHADE_TEST_CRASH_MARKER", str(tmp_path / "crashed"))
    summary = run_batch(load_manifest(_manifest(tmp_path)), workers=2, progress=False,
                        runner=crash_once)
    assert (tmp_path / "crashed").exists()  # the worker did die
    assert summary.rendered == 7 and not summary.failures and summary.retried >= 1
    _check_outputs(renderer, tmp_path)


def test_a_killed_batch_resumes_without_losing_or_repeating_frames(tmp_path: Path) -> None:
    frames = 60
    text = (f"[[jobs]]\nname = 'spin'\nscene = '{SCENES / 'materials.toml'}'\n"
            f"output = 'out'\nturntable = {frames}\nsize = [96, 64]\n")
    path = _manifest(tmp_path, text)
    command = [sys.executable, "-m", "pyshade", "batch", str(path), "--workers", "1"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE,
                               stderr=subprocess.DEVNULL, start_new_session=True)
    out = tmp_path / "out"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(list(out.glob("frame_*.png"))) < 10:
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)  # the batch and its worker, mid-run
    process.wait()
    done_before = len(list(out.glob("frame_*.png")))
    assert 10 <= done_before < frames, done_before
    summary = run_batch(load_manifest(path), workers=1, progress=False)
    assert summary.skipped + summary.rendered == frames and not summary.failures
    assert summary.rendered == frames - done_before  # nothing rendered twice
    assert sorted(p.name for p in out.glob("frame_*.png")) == [
        f"frame_{i:05d}.png" for i in range(frames)]
    assert not list(out.glob(".*.tmp"))
    for png in out.glob("frame_*.png"):
        with Image.open(png) as image:
            image.load()  # complete, readable files


@pytest.mark.parametrize("dask", [False, True])
def test_a_missing_scene_fails_once_and_moves_the_progress_bar(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
        dask: bool) -> None:
    if dask:
        pytest.importorskip("dask.distributed")
    from ..support.batch_helpers import count_attempts

    attempts = tmp_path / "attempts.txt"
    monkeypatch.setenv("PYSHADE_TEST_ATTEMPTS", str(attempts))
    text = MANIFEST + f"\n[[jobs]]\nname = 'broken'\nscene = '{tmp_path / 'gone.toml'}'\n" \
                      "output = 'out/broken'\n"
    summary = run_batch(load_manifest(_manifest(tmp_path, text)), workers=2, dask=dask,
                        retries=3, runner=count_attempts)
    assert summary.rendered == 7 and summary.retried == 0
    assert list(summary.failures) == ["broken"] and "gone.toml" in summary.failures["broken"]
    tried = attempts.read_text().split()
    assert tried.count("broken") == 1 and len(tried) == 8  # every job ran exactly once
    bar = capsys.readouterr().err.strip().split("\r")[-1]
    assert bar == f"[{'#' * 30}] 8/8 (1 failed)", bar  # the failed job counts as done


def test_manifest_paths_become_absolute(tmp_path: Path, monkeypatch: pytest.MonkeyPatch
                                        ) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "batch").mkdir()
    _manifest(tmp_path / "batch", "[[jobs]]\nscene = 'scenes/a.toml'\noutput = 'out/a'\n")
    job, = load_manifest(Path("batch/manifest.toml"))  # a relative manifest path
    assert job.scene == tmp_path / "batch/scenes/a.toml" and job.scene.is_absolute()
    assert job.stem == tmp_path / "batch/out/a"
    relative = replace(job, scene=Path("x/../s.toml"), stem=Path("o"))
    assert relative.absolute().scene == tmp_path / "s.toml"
    assert relative.absolute().stem == tmp_path / "o"


def test_a_jobs_files_are_the_files_save_outputs_writes(renderer: Renderer,
                                                        tmp_path: Path) -> None:
    # Every output, uv and albedo included: complete() looks for exactly these files.
    scene = load_scene(SCENES / "textured.toml").with_size((24, 16))
    scene = replace(scene, background=(*scene.background[:3], 0.5))
    outputs = tuple(OUTPUTS)
    frame = renderer.render(scene, outputs=outputs)
    written = save_outputs(frame, tmp_path / "f")
    job = Job(id="f", scene=SCENES / "textured.toml", stem=tmp_path / "f", outputs=outputs)
    assert sorted(job.files()) == sorted(written)
    assert job.complete()
