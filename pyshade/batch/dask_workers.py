"""Dask workers for ``pyshade batch --dask --devices``: a worker plugin that gives each
worker of a local cluster its EGL device (imported only when Dask is used).

LocalCluster names its workers 0, 1, ...; worker ``name`` takes round-robin slot
``name``, so a worker the nanny restarts after a crash keeps its device.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from distributed import WorkerPlugin

from ..errors import PyshadeError
from .worker_devices import device_backend, use_backend


class BackendPlugin(WorkerPlugin):  # type: ignore[misc]
    """Sets each worker's backend as it starts (``backend``, or its device slot)."""

    name = "pyshade-backend"

    def __init__(self, devices: Sequence[int] | None, backend: str | None) -> None:
        self.devices = tuple(devices) if devices else None
        self.backend = backend

    def setup(self, worker: Any) -> None:
        if not self.devices:
            use_backend(self.backend)
            return
        slot = worker.name
        if isinstance(slot, str) and slot.isdigit():
            slot = int(slot)
        if not isinstance(slot, int):
            raise PyshadeError(f"Dask worker {worker.name!r} has no slot number; --devices "
                               "needs the local cluster's workers, named 0, 1, ...")
        use_backend(device_backend(self.devices, slot), slot)
