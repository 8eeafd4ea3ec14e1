"""Finding the GLSL file under test and pasting its includes.

A relative name is looked for beside the calling test file, then in the current folder,
then in pyshade's ``shaders/`` library; an absolute path is taken as it is. Inside a
user's file, ``#include "x.glsl"`` is looked for beside that file first, then in the
library (so ``#include "lighting/blinn.glsl"`` reaches pyshade's functions); the library's
own files include from the library. Every pasted line remembers its file and line, so a
compile error names the user's file.
"""

from __future__ import annotations

from pathlib import Path

from ...errors import ShaderCompileError
from ...variant.source import GLSL_VERSION, AssembledSource, paste_includes, shader_root


def resolve(include: str, near: Path | None) -> Path:
    """The file ``include`` names: beside ``near`` (a folder), the current folder, or the
    library."""
    given = Path(include)
    if given.is_absolute():
        if given.is_file():
            return given
        raise ShaderCompileError(f"GLSL file {str(given)!r} does not exist")
    library = shader_root()
    folders = [*([near] if near is not None else []), Path.cwd(), library]
    for folder in folders:
        if (folder / given).is_file():
            return (folder / given).resolve()
    looked = ", ".join(map(str, folders))
    raise ShaderCompileError(f"GLSL file {include!r} not found in {looked}; give a path "
                             "relative to the test file or the current folder, or a file "
                             "of pyshade's shaders/ such as 'lighting/blinn.glsl'")


def assemble_file(path: Path, defines: tuple[str, ...], version: str | None = None
                  ) -> AssembledSource:
    """``version``, the defines, then ``path`` with its includes pasted in (pyshade's own
    assembler, pyshade.variant.source.paste_includes, with a user's file's includes looked
    for beside it first)."""
    library = shader_root().resolve()

    def label(file: Path) -> str:
        return str(file.relative_to(library)) if file.is_relative_to(library) else str(file)

    def find(name: str, including: Path) -> Path:
        own = [] if including.is_relative_to(library) else [including.parent / name]
        for candidate in (*own, library / name):
            if candidate.is_file():
                return candidate.resolve()
        raise ShaderCompileError(f"GLSL file {name!r} (included from {label(including)}) not "
                                 f"found beside it or in pyshade's library {library}")

    return paste_includes(path.resolve(), find, label, (version or GLSL_VERSION,), defines)
