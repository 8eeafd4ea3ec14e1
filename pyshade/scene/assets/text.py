"""Text mesh files in whatever encoding they were written (UTF-8, else detected)."""

from __future__ import annotations

from pathlib import Path

from ...errors import MeshError


def read_text(path: Path) -> str:
    """The file as text: UTF-8 when it decodes, else the encoding charset-normalizer finds
    (old exporters write Latin-1 or Windows code pages in names and comments)."""
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise MeshError(f"mesh file {str(path)!r} cannot be read: {exc.strerror or exc}") from None
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        pass
    from charset_normalizer import from_bytes

    best = from_bytes(raw).best()
    if best is None:
        raise MeshError(f"mesh file {str(path)!r} is not text in any encoding found; is it a "
                        "binary file with a text format's suffix?")
    return str(best)
