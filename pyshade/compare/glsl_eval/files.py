"""Finding the GLSL file under test and pasting its includes.

A relative name is looked for beside the calling test file, then in the current folder,
then in pyshade's ``shaders/`` library; an absolute path is taken as it is. Inside a
user's file, ``#include "x.glsl"`` is looked for beside that file first, then in the
library (so ``#include "lighting/blinn.glsl"`` reaches pyshade's functions); the library's
own files include from the library. Every pasted line remembers its file and line, so a
compile error names the user's file.
"""

from __future__ import annotations

import re
from pathlib import Path

from ...errors import ShaderCompileError
from ...variant.source import GLSL_VERSION, AssembledSource, shader_root

_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')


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
    """``version``, the defines, then ``path`` with its includes pasted in.

    A file is pasted once when its first paste was unconditional; a paste inside an
    #if block may be dropped by the preprocessor, so a later include pastes it again (the
    include guards keep a second copy inert), as pyshade's own assembler does.
    """
    library = shader_root().resolve()
    lines = [version or GLSL_VERSION]
    origins: list[tuple[str, int]] = [("<version>", 1)]
    for index, define in enumerate(defines, start=1):
        lines.append(f"#define {define}")
        origins.append(("<defines>", index))
    unconditional: set[Path] = set()

    def label(file: Path) -> str:
        return str(file.relative_to(library)) if file.is_relative_to(library) else str(file)

    def find(name: str, including: Path) -> Path:
        own = [] if including.is_relative_to(library) else [including.parent / name]
        for candidate in (*own, library / name):
            if candidate.is_file():
                return candidate.resolve()
        raise ShaderCompileError(f"GLSL file {name!r} (included from {label(including)}) not "
                                 f"found beside it or in pyshade's library {library}")

    def visit(file: Path, stack: tuple[Path, ...], depth: int) -> None:
        if file in stack:
            chain = " -> ".join(label(f) for f in (*stack, file))
            raise ShaderCompileError(f"GLSL include cycle: {chain}")
        if file in unconditional:
            return
        if depth == 0:
            unconditional.add(file)
        text = file.read_text().splitlines()
        guard = _include_guard(text)
        open_blocks = 0
        for number, line in enumerate(text, start=1):
            match = _INCLUDE.match(line)
            if match:
                visit(find(match.group(1), file), (*stack, file), depth + open_blocks)
                continue
            lines.append(line)
            origins.append((label(file), number))
            directive = line.strip()
            if directive.startswith("#if") and number != guard:
                open_blocks += 1
            elif directive.startswith("#endif") and open_blocks:
                open_blocks -= 1

    visit(path.resolve(), (), 0)
    return AssembledSource("\n".join(lines) + "\n", tuple(origins))


def _include_guard(lines: list[str]) -> int | None:
    """The line of a file's include guard (#ifndef X then #define X), if it has one."""
    directives = [(i, line.split()) for i, line in enumerate(lines, start=1)
                  if line.strip().startswith("#")]
    if len(directives) >= 2:
        (i, first), (_, second) = directives[0], directives[1]
        if first[:1] == ["#ifndef"] and second[:1] == ["#define"] and first[1:2] == second[1:2]:
            return i
    return None
