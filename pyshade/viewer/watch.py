"""``--watch``: notice when the scene file, an image it names or a GLSL file changes (by
polling)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path

from ..scene import Scene

GLSL_SUFFIXES = (".glsl", ".vert", ".geom", ".frag")


def glsl_files(root: Path) -> list[Path]:
    """Every GLSL file under ``root`` (the library and the programs)."""
    return sorted(p for p in root.rglob("*") if p.suffix in GLSL_SUFFIXES)


def scene_files(source: Path, scene: Scene) -> list[Path]:
    """The file a scene came from and the image files it names: its materials' textures
    and its environment's images (mesh files a scene file names are not recorded in the
    scene, so they are not watched)."""
    paths = [source]
    for obj in scene.objects:
        material = obj.material
        for texture in (material.texture, material.emission_texture,
                        material.specular_texture, material.opacity_texture):
            if texture is not None and texture.image is not None and texture.data is None:
                paths.append(Path(texture.image))
    environment = scene.environment
    if environment is not None:
        paths += [Path(face) for face in environment.faces or ()]
        paths += [Path(environment.equirect)] if environment.equirect else []
    return list(dict.fromkeys(paths))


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

    def rescan(self) -> None:
        """Take the files as they are now as seen (after the set of files changed)."""
        self._seen = self._snapshot()

    def changed(self) -> bool:
        now = self._snapshot()
        if now == self._seen:
            return False
        self._seen = now
        return True
