"""``--watch``: notice when the scene file or a GLSL file changes (by polling)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path

GLSL_SUFFIXES = (".glsl", ".vert", ".geom", ".frag")


def glsl_files(root: Path) -> list[Path]:
    """Every GLSL file under ``root`` (the library and the programs)."""
    return sorted(p for p in root.rglob("*") if p.suffix in GLSL_SUFFIXES)


class FileWatcher:
    """Polls a set of files; :meth:`changed` is true once after any of them is modified,
    created or deleted. A file is compared by modification time (ns) and size, read with
    one ``stat`` each: cheap enough to poll a few times a second."""

    def __init__(self, files: Callable[[], Iterable[Path]]) -> None:
        self._files = files
        self._seen = self._snapshot()

    def _snapshot(self) -> dict[Path, tuple[int, int] | None]:
        snapshot: dict[Path, tuple[int, int] | None] = {}
        for path in self._files():
            try:
                status = path.stat()
            except OSError:  # deleted, or being replaced by an editor
                snapshot[path] = None
            else:
                snapshot[path] = (status.st_mtime_ns, status.st_size)
        return snapshot

    def changed(self) -> bool:
        now = self._snapshot()
        if now == self._seen:
            return False
        self._seen = now
        return True
