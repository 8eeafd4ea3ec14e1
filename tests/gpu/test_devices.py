"""Choosing the EGL device: egl:N through the argument, PYSHADE_BACKEND and --backend;
`pyshade devices`; an index out of range as one clear error; the round robin of
`pyshade batch --devices`."""

from __future__ import annotations

import multiprocessing
import re
import subprocess
import sys
from pathlib import Path

import moderngl
import numpy as np
import pytest
from PIL import Image

from pyshade.batch import turntable, worker_devices
from pyshade.batch.jobs import load_manifest, run_batch
from pyshade.cli import main
from pyshade.errors import BackendError, PyshadeError
from pyshade.gpu import context
from pyshade.gpu.egl_devices import device_count, egl_devices
from pyshade.render import get_renderer
from pyshade.scene import load_scene

from ..conftest import REQUIRED, ROOT, SCENES


@pytest.fixture(scope="module")
def count() -> int:
    try:
        found = device_count()
    except BackendError as exc:
        if "egl" in REQUIRED:
            raise
        pytest.skip(f"EGL devices cannot be enumerated: {exc}")
    if found == 0 and "egl" not in REQUIRED:
        pytest.skip("EGL lists no devices here")
    assert found >= 1
    return found


def test_the_count_is_the_one_glcontext_sees(count: int) -> None:
    # An independent reading: glcontext's own eglQueryDevicesEXT call, through moderngl.
    last = moderngl.create_standalone_context(backend="egl", device_index=count - 1)
    last.release()
    with pytest.raises(Exception, match=rf"found {count} devices"):
        moderngl.create_standalone_context(backend="egl", device_index=count)
    assert [device.index for device in egl_devices()] == list(range(count))


def test_egl_n_is_device_n(count: int) -> None:
    for index in range(count):
        ctx, name = context.get_context(f"egl:{index}")
        assert name == ("egl" if index == 0 else f"egl:{index}")
        direct = moderngl.create_standalone_context(backend="egl", device_index=index)
        try:
            with ctx:
                ours = [ctx.info[key] for key in ("GL_VENDOR", "GL_RENDERER", "GL_VERSION")]
            with direct:
                theirs = [direct.info[key] for key in ("GL_VENDOR", "GL_RENDERER",
                                                       "GL_VERSION")]
            assert ours == theirs and all(ours)
        finally:
            direct.release()
    # egl and egl:0 are one device, one context, one renderer.
    assert context.get_context("egl")[0] is context.get_context("EGL:0")[0]
    assert get_renderer("egl:0") is get_renderer("egl")
    scene = load_scene(SCENES / "spot.toml").with_size((32, 32))
    np.testing.assert_array_equal(get_renderer(f"egl:{count - 1}").render(scene).color,
                                  get_renderer("egl").render(scene).color)


def test_environment_variable_picks_the_device(count: int,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PYSHADE_BACKEND", f"egl:{count - 1}")
    assert context.resolve_backend(None) == [context.egl_name(count - 1)]
    assert get_renderer().backend == context.egl_name(count - 1)


@pytest.mark.parametrize("source", ["argument", "environment", "command line"])
def test_a_device_out_of_range_is_one_clear_error(count: int, source: str,
                                                  monkeypatch: pytest.MonkeyPatch,
                                                  capsys: pytest.CaptureFixture[str],
                                                  tmp_path: Path) -> None:
    expected = (rf"EGL device {count + 2} does not exist: this machine has {count} EGL "
                rf"devices? \(egl:0.*\); list them with `pyshade devices`")
    if source == "argument":
        with pytest.raises(BackendError, match=expected):
            get_renderer(f"egl:{count + 2}")
    elif source == "environment":
        monkeypatch.setenv("PYSHADE_BACKEND", f"egl:{count + 2}")
        with pytest.raises(BackendError, match=expected):
            context.get_context()
    else:
        assert main(["render", str(SCENES / "spot.toml"), "-o", f"{tmp_path}/x.png",
                     "--backend", f"egl:{count + 2}"]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and re.search(expected, err), err


@pytest.mark.parametrize("name", ["egl:x", "egl:-1", "egl:", "egl:1.5"])
def test_malformed_device_names(name: str) -> None:
    with pytest.raises(BackendError, match=r"an EGL device is egl:N with N = 0, 1"):
        context.resolve_backend(name)
    with pytest.raises(SystemExit) as exited:
        main(["render", "s.toml", "-o", "o.png", "--backend", name])
    assert exited.value.code == 2


def test_glcontext_device_variable_cannot_contradict_the_choice(
        count: int, monkeypatch: pytest.MonkeyPatch) -> None:
    # glcontext lets GLCONTEXT_DEVICE_INDEX override the index it is given: refuse it.
    monkeypatch.setattr(context, "_contexts", {})
    monkeypatch.setenv("GLCONTEXT_DEVICE_INDEX", str(count))
    with pytest.raises(BackendError, match=rf"GLCONTEXT_DEVICE_INDEX={count} overrides"):
        context.get_context("egl:0")
    # Plain "egl" is glcontext's default device, so the variable chooses it.
    assert context.resolve_backend("egl") == [context.egl_name(count)]


def test_devices_command_lists_every_device(count: int,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["devices"]) == 0
    lines = capsys.readouterr().out.splitlines()
    for index in range(count):
        ctx, _ = context.get_context(f"egl:{index}")
        with ctx:
            vendor, renderer = ctx.info["GL_VENDOR"], ctx.info["GL_RENDERER"]
        row = next(line for line in lines if line.split()[:2] == [str(index), f"egl:{index}"])
        assert f"{vendor} | {renderer} |" in row
    try:
        osmesa, _ = context.get_context("osmesa")
    except BackendError:
        assert any(line.split()[1] == "osmesa" and "unusable" in line for line in lines[1:-1])
    else:
        row = next(line for line in lines if line.split()[:2] == ["-", "osmesa"])
        with osmesa:
            assert osmesa.info["GL_RENDERER"] in row
    assert f"{count} EGL device(s)" in lines[-1]


def test_devices_command_in_a_fresh_process(count: int) -> None:
    done = subprocess.run([sys.executable, "-m", "pyshade", "devices"], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert sum(line.split()[1].startswith("egl:") for line in done.stdout.splitlines()[1:-1]
               ) == count


def test_round_robin_over_devices() -> None:
    assert [worker_devices.device_backend((0, 1), k) for k in range(5)] == [
        "egl", "egl:1", "egl", "egl:1", "egl"]
    assert [worker_devices.device_backend((2, 0, 1), k) for k in range(4)] == [
        "egl:2", "egl", "egl:1", "egl:2"]


def test_each_local_worker_takes_the_next_slot(count: int,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    # The pool initialiser, run here twice as two workers would run it.
    monkeypatch.setattr(worker_devices, "_backend", None)
    monkeypatch.setattr(worker_devices, "_slot", None)
    slots = multiprocessing.get_context("spawn").Value("i", 0)
    devices = tuple(range(count)) * 2
    taken = []
    for _ in range(2):
        worker_devices.start_local_worker(slots, devices, None)
        taken.append((worker_devices.current_slot(), worker_devices.current_backend()))
    assert taken == [(0, "egl"), (1, context.egl_name(1 % count))]
    assert slots.value == 2


MANIFEST = f"""
[defaults]
size = [32, 32]

[[jobs]]
name = "spin"
scene = "{SCENES / 'materials.toml'}"
output = "out/spin"
turntable = 6
"""


@pytest.mark.parametrize("dask", [False, True])
def test_batch_spreads_workers_over_devices(count: int, tmp_path: Path, dask: bool) -> None:
    if dask:
        pytest.importorskip("dask.distributed")
    from ..support.batch_helpers import report_slot

    folder = tmp_path
    (folder / "m.toml").write_text(MANIFEST)
    devices = tuple(range(count)) * 2  # two workers per device (one device here: 0,0)
    summary = run_batch(load_manifest(folder / "m.toml"), workers=len(devices), dask=dask,
                        devices=devices, progress=False, runner=report_slot)
    assert summary.rendered == 6 and not summary.failures
    # Each frame names its worker's slot and backend; slot k is on devices[k % n].
    for key in summary.frames_by_backend:
        backend, _, slot = key.partition("@slot")
        assert backend == worker_devices.device_backend(devices, int(slot))
        assert int(slot) < len(devices)
    if dask:  # LocalCluster's workers are named 0..n-1, so every slot is taken once
        assert len(summary.workers) == len(devices)
    scene = load_scene(SCENES / "materials.toml").with_size((32, 32))
    expected = get_renderer("egl").render(list(turntable(scene, 6))[4]).color
    np.testing.assert_array_equal(np.asarray(Image.open(folder / "out/spin/frame_00004.png")),
                                  expected)


def test_device_choices_that_cannot_work_fail_before_any_worker(
        count: int, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "m.toml"
    path.write_text(MANIFEST)
    assert main(["batch", str(path), "--devices", f"0,{count}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"EGL device {count} does not exist" in err
    assert main(["batch", str(path), "--devices", "0", "--backend", "osmesa"]) == 2
    assert "give one of them" in capsys.readouterr().err
    with pytest.raises(PyshadeError, match="start each `dask worker` with PYSHADE_BACKEND"):
        run_batch(load_manifest(path), scheduler="tcp://127.0.0.1:1", devices=(0,))
    with pytest.raises(SystemExit):
        main(["batch", str(path), "--devices", "0,x"])
    assert not (tmp_path / "out").exists()  # nothing was rendered
