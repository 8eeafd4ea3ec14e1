"""``pyshade batch``: a job manifest rendered by local worker processes or on Dask."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import PyshadeError
from .options import BACKEND_HELP, backend, devices

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    batch = commands.add_parser("batch", help="render a job manifest (TOML or JSONL)")
    batch.set_defaults(run=run)
    batch.add_argument("manifest", type=Path)
    batch.add_argument("--workers", type=int, default=None,
                       help="worker processes, each with its own GL context (default 1, or "
                       "one per device of --devices)")
    batch.add_argument("--dask", action="store_true",
                       help="run on a local Dask cluster of --workers processes")
    batch.add_argument("--scheduler", metavar="ADDRESS",
                       help="run on the Dask cluster at ADDRESS (tcp://host:8786)")
    batch.add_argument("--retries", type=int, default=2,
                       help="times a failing job is retried before it is reported (default "
                       "2); bad input (a missing or malformed scene) fails at once")
    batch.add_argument("--backend", type=backend, default=None,
                       help="every worker's backend: " + BACKEND_HELP.split(": ", 1)[1])
    batch.add_argument("--devices", type=devices, metavar="N,M,...",
                       help="spread the workers over these EGL devices, round robin: worker "
                       "k renders on the (k mod count)-th (e.g. 0,1)")


def run(args: argparse.Namespace) -> int:
    """0 when every job is rendered or was already complete, 1 when any failed."""
    from ..batch.jobs import load_manifest, run_batch

    workers = args.workers if args.workers is not None else len(args.devices or (0,))
    if workers < 1 or args.retries < 0:
        raise PyshadeError("--workers must be at least 1 and --retries at least 0")
    jobs = load_manifest(args.manifest)
    summary = run_batch(jobs, workers=workers, dask=args.dask, scheduler=args.scheduler,
                        retries=args.retries, backend=args.backend, devices=args.devices)
    print("\n".join(summary.lines()))
    return 1 if summary.failures else 0
