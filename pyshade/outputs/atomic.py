"""Writing files so that nothing half-written is ever left under the final name."""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def write_atomically(path: str | Path, write: Callable[[io.BufferedWriter], None]) -> Path:
    """Write through ``write`` into a temporary file beside ``path``, then rename it.

    The temporary name starts with a dot and ends in ``.tmp`` (a killed run may leave one;
    ``pyshade.batch.jobs`` removes them). The file gets the usual permissions (``0666 & ~umask``;
    mkstemp alone would give 0600).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(temporary, 0o666 & ~mask)
        with os.fdopen(handle, "wb") as stream:
            write(stream)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path
