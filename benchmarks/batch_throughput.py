"""Batch throughput: the same manifest with 1 and 2 local workers and a 2-worker Dask
LocalCluster.

    .venv/bin/python benchmarks/batch_throughput.py [--frames 120] [--size 256x256]

The manifest is a turntable of scenes/showcase.toml (colour and mask outputs); each run
writes into a fresh folder, so nothing is skipped. Frames per second include starting
the workers (and the cluster), as a user's batch pays them.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from pyshade.batch.jobs import load_manifest, run_batch

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--size", default="256x256")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    print(f"{args.frames}-frame turntable of scenes/showcase.toml at {width}x{height}, "
          "outputs color + mask\n")
    print("| executor | workers | seconds | frames/s |")
    print("|---|---|---|---|")
    for label, workers, dask in (("local processes", 1, False), ("local processes", 2, False),
                                 ("Dask LocalCluster", 2, True)):
        with tempfile.TemporaryDirectory() as folder:
            manifest = Path(folder) / "manifest.toml"
            manifest.write_text(
                f"[[jobs]]\nname = 'spin'\nscene = '{ROOT / 'scenes' / 'showcase.toml'}'\n"
                f"output = 'frames'\nturntable = {args.frames}\nsize = [{width}, {height}]\n"
                "outputs = ['color', 'mask']\n")
            started = time.perf_counter()
            summary = run_batch(load_manifest(manifest), workers=workers, dask=dask,
                                progress=False)
            seconds = time.perf_counter() - started
            assert summary.rendered == args.frames and not summary.failures
            print(f"| {label} | {workers} | {seconds:.2f} | {args.frames / seconds:.1f} |")


if __name__ == "__main__":
    main()
