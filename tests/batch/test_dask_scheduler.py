"""`pyshade batch --scheduler` against a real Dask scheduler and worker, each started as
its own process in another folder than the client's, and against no scheduler at all."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.batch.jobs import SCHEDULER_TIMEOUT_S
from pyshade.cli import main
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import ROOT, SCENES

pytest.importorskip("dask.distributed")


def _start(command: list[str], folder: Path) -> subprocess.Popen[bytes]:
    # Its own session, so the worker's nanny and its child stop with it.
    return subprocess.Popen(command, cwd=folder, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)


def _stop(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[str]:
    """A scheduler and one worker of two threads (jobs on two threads share its one GL
    context), both running in tmp_path/elsewhere."""
    from dask.distributed import Client

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    info = elsewhere / "scheduler.json"
    scheduler = _start([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host",
                        "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file",
                        str(info)], elsewhere)
    worker = None
    try:
        deadline = time.monotonic() + 120
        while not info.is_file() and time.monotonic() < deadline:
            assert scheduler.poll() is None, "the scheduler exited"
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        worker = _start([sys.executable, "-m", "distributed.cli.dask_worker", address,
                         "--nthreads", "2", "--nworkers", "1", "--no-dashboard",
                         "--local-directory", str(elsewhere)], elsewhere)
        with Client(address, timeout="60s") as client:
            client.wait_for_workers(1, timeout=120)
            folders = client.run(os.getcwd)
            assert [Path(f).resolve() for f in folders.values()] == [elsewhere.resolve()]
        yield address
    finally:
        if worker is not None:
            _stop(worker)
        _stop(scheduler)


def test_manifest_relative_paths_reach_a_worker_in_another_folder(
        cluster: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str], renderer: Renderer) -> None:
    project = tmp_path / "project"
    (project / "scenes").mkdir(parents=True)
    shutil.copy(SCENES / "spot.toml", project / "scenes/spot.toml")
    (project / "manifest.toml").write_text(
        "[defaults]\nsize = [40, 32]\noutputs = ['color', 'mask']\n\n"
        "[[jobs]]\nscene = 'scenes/spot.toml'\noutput = 'out/spot'\nturntable = 12\n")
    monkeypatch.chdir(project)  # the client runs here, the worker in ../elsewhere
    assert main(["batch", "manifest.toml", "--scheduler", cluster]) == 0
    out = capsys.readouterr().out
    assert "12 frames rendered" in out and "0 failed" in out, out
    from pyshade.batch import turntable

    scene = load_scene(SCENES / "spot.toml").with_size((40, 32))
    for index, view in enumerate(turntable(scene, 12)):
        png = project / f"out/spot/frame_{index:05d}.png"
        np.testing.assert_array_equal(np.asarray(Image.open(png)), renderer.render(view).color)
        assert (project / f"out/spot/frame_{index:05d}.mask.png").is_file()
    assert not (tmp_path / "elsewhere/out").exists()
    # Run again: nothing left to do, the scheduler is still asked, nothing is rewritten.
    first = (project / "out/spot/frame_00000.png").stat().st_mtime_ns
    assert main(["batch", "manifest.toml", "--scheduler", cluster]) == 0
    out = capsys.readouterr().out
    assert "0 frames rendered, 12 already complete, 0 failed" in out, out
    assert (project / "out/spot/frame_00000.png").stat().st_mtime_ns == first


def test_an_unreachable_scheduler_is_one_line_and_exit_2(tmp_path: Path) -> None:
    with socket.socket() as probe:  # a port nothing listens on once this closes
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    manifest = tmp_path / "m.toml"
    manifest.write_text(f"[[jobs]]\nscene = '{SCENES / 'spot.toml'}'\noutput = 'out/a'\n")
    # pyshade gives up on a scheduler after its own short connect timeout, not Dask's
    # 30 s default; the subprocess timeout is only a hang guard (TimeoutExpired fails).
    assert SCHEDULER_TIMEOUT_S < 30
    done = subprocess.run([sys.executable, "-m", "pyshade", "batch", str(manifest),
                           "--scheduler", f"tcp://127.0.0.1:{port}"], cwd=ROOT,
                          capture_output=True, text=True, timeout=25)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1, done.stderr
    assert done.stderr.startswith(f"pyshade: error: no Dask scheduler answered at "
                                  f"tcp://127.0.0.1:{port}")
    assert "`dask scheduler`" in done.stderr
    assert not (tmp_path / "out").exists()


def _closed_port() -> int:
    with socket.socket() as probe:  # a port nothing listens on once this closes
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def test_an_unreachable_scheduler_is_reported_with_nothing_to_do(tmp_path: Path) -> None:
    # Every job of the manifest is already complete: no work, but the address is still
    # checked, so a wrong --scheduler is said now rather than on the first real batch.
    port = _closed_port()
    manifest = tmp_path / "m.toml"
    manifest.write_text(f"[[jobs]]\nscene = '{SCENES / 'spot.toml'}'\noutput = 'out/a'\n")
    (tmp_path / "out").mkdir()
    (tmp_path / "out/a.png").write_bytes(b"complete")
    done = subprocess.run([sys.executable, "-m", "pyshade", "batch", str(manifest),
                           "--scheduler", f"tcp://127.0.0.1:{port}"], cwd=ROOT,
                          capture_output=True, text=True, timeout=25)  # a hang guard only
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr.count("\n") == 1, done.stderr
    assert done.stderr.startswith(f"pyshade: error: no Dask scheduler answered at "
                                  f"tcp://127.0.0.1:{port}")
    assert "already complete" not in done.stdout
    assert (tmp_path / "out/a.png").read_bytes() == b"complete"
