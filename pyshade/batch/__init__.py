"""Many frames: turntables and lists of scenes on one renderer (:mod:`.frames`), job
manifests on worker processes or Dask (:mod:`.jobs`), workers spread over EGL devices
(:mod:`.worker_devices`, :mod:`.dask_workers`)."""

from .frames import BatchResult, render_batch, turntable

__all__ = ["BatchResult", "render_batch", "turntable"]
