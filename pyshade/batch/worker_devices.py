"""Which GL backend each batch worker process renders on.

``--backend B`` puts every worker on B. ``--devices 0,1`` spreads them round robin: the
worker started k-th (k = 0, 1, ...) renders on EGL device ``devices[k % len(devices)]``,
so 4 workers on ``0,1`` give devices 0, 1, 0, 1. A worker keeps its device for its life;
one started to replace a dead worker takes the next slot of the same rotation.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ..errors import PyshadeError
from ..gpu.context import egl_name, parse_backend
from ..gpu.egl_devices import check_device_index

# This process's backend for batch jobs (None: the backend argument's default,
# PYSHADE_BACKEND, then auto). Set once when a worker starts.
_backend: str | None = None
_slot: int | None = None


def device_backend(devices: Sequence[int], slot: int) -> str:
    """The backend name of worker ``slot`` under round robin over ``devices``."""
    return egl_name(devices[slot % len(devices)])


def check_worker_choice(devices: Sequence[int] | None, backend: str | None) -> None:
    """Raise one clear error before any worker starts, for a device that does not exist
    or a backend that contradicts ``devices``."""
    if backend is not None:
        parse_backend(backend)  # the error names the allowed forms
    if not devices:
        return
    if backend is not None and backend.strip().lower() not in ("egl", "auto"):
        raise PyshadeError(f"--backend {backend} and --devices both choose where workers "
                           "render; give one of them (--devices implies EGL)")
    for device in devices:
        if device < 0:
            raise PyshadeError(f"--devices has {device}; EGL devices are numbered 0, 1, ... "
                               "(list them with `pyshade devices`)")
        check_device_index(device)


def use_backend(backend: str | None, slot: int | None = None) -> None:
    """Make ``backend`` this process's backend for batch jobs and create its context."""
    global _backend, _slot
    from ..render.renderer import get_renderer

    _backend, _slot = backend, slot
    get_renderer(backend)


def current_backend() -> str | None:
    """The backend this worker process was given (None: the default choice)."""
    return _backend


def current_slot() -> int | None:
    """This worker's place in the round robin (None outside --devices workers)."""
    return _slot


def start_local_worker(counter: Any, devices: Sequence[int] | None,
                       backend: str | None) -> None:
    """ProcessPoolExecutor initialiser: take the next slot of the rotation (``counter``
    is a shared multiprocessing integer) and create that device's context."""
    if not devices:
        use_backend(backend)
        return
    with counter.get_lock():
        slot = int(counter.value)
        counter.value += 1
    use_backend(device_backend(devices, slot), slot)
