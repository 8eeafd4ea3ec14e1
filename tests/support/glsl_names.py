"""What GLSL text says about preprocessor names and uniforms (comments removed first).

Regular expressions over pyshade's own shaders, which put one directive or declaration
on a line: enough to hold the switch table to the GLSL without a GLSL parser.
"""

from __future__ import annotations

import re
from pathlib import Path

from pyshade.variant.source import shader_root

_COMMENTS = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
_DIRECTIVE = re.compile(r"^\s*#\s*(ifdef|ifndef|if|elif|define)\b(.*)$", re.M)
_NAME = re.compile(r"\b[A-Z][A-Z0-9_]*\b")
_PYSHADE = re.compile(r"\bPYSHADE_[A-Z0-9_]+\b")
_UNIFORM = re.compile(r"^\s*uniform\s+\w+\s+(u_\w+)\s*(?:\[\s*\d+\s*\])?\s*;", re.M)


def strip_comments(text: str) -> str:
    return _COMMENTS.sub("", text)


def code(path: Path | str) -> str:
    """A shader file's text (a path under shaders/ or absolute) without its comments."""
    path = Path(path)
    full = path if path.is_absolute() else shader_root() / path
    return strip_comments(full.read_text())


def shader_files() -> list[Path]:
    return sorted(p for p in shader_root().rglob("*") if p.suffix in
                  (".glsl", ".vert", ".geom", ".frag"))


def tested_names(text: str) -> set[str]:
    """Names an #ifdef, #ifndef, #if or #elif tests."""
    return {name for kind, rest in _DIRECTIVE.findall(text) if kind != "define"
            for name in _NAME.findall(rest.replace("defined", " "))}


def defined_names(text: str) -> set[str]:
    """Names a #define defines (a function-like macro by its name)."""
    return {match.group(0) for kind, rest in _DIRECTIVE.findall(text) if kind == "define"
            if (match := _NAME.search(rest))}


def pyshade_names(text: str) -> set[str]:
    """Every PYSHADE_* token of the code."""
    return set(_PYSHADE.findall(text))


def uniforms(text: str) -> set[str]:
    """The u_* uniforms declared (arrays by their name)."""
    return set(_UNIFORM.findall(text))


def uber_block(text: str) -> str:
    """The lines between ``#ifdef PYSHADE_UBER`` and its ``#endif``."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.split() == ["#ifdef", "PYSHADE_UBER"])
    depth = 0
    for i in range(start, len(lines)):
        word = lines[i].strip().split(" ")[0]
        depth += word.startswith("#if")
        depth -= word == "#endif"
        if depth == 0:
            return "\n".join(lines[start + 1:i])
    raise AssertionError("#ifdef PYSHADE_UBER has no #endif")


def aliases(text: str) -> dict[str, str]:
    """``#define NAME u_x`` lines (object-like macros naming a uniform): NAME -> u_x."""
    return dict(re.findall(r"^\s*#\s*define\s+(PYSHADE_\w+)\s+(u_\w+)\s*$", text, re.M))


def defaults(text: str) -> dict[str, str]:
    """``#ifndef NAME`` / ``#define NAME value`` / ``#endif``: NAME -> value."""
    found = re.findall(r"^\s*#\s*ifndef\s+(\w+)\s*\n\s*#\s*define\s+(\w+)\s+(.+?)\s*\n"
                       r"\s*#\s*endif", text, re.M)
    return {name: value for name, again, value in found if name == again}


def int_constants(text: str, prefix: str) -> dict[str, int]:
    """``#define PREFIX_NAME 3`` lines: "name" -> 3."""
    return {name.lower(): int(value) for name, value in
            re.findall(rf"^\s*#\s*define\s+{prefix}_(\w+)\s+(\d+)\s*$", text, re.M)}
