"""List the functions over 60 lines and the classes over 300 lines in Python sources.

A function's or class's length runs from its first decorator (or its ``def``/``class``
line when it has none) to its last line (``end_lineno``), docstring and comments
included: what a reader has to hold in view. Nested functions and methods are measured
on their own as well as inside what holds them.

    python scripts/code_shape.py                 # pyshade/, exit 1 when anything is over
    python scripts/code_shape.py benchmarks tests --function-limit 60 --class-limit 300

One line per offender, ``path:line name N lines``, sorted by path and line; exit 0 when
there is none, 1 when there is any, 2 when a file cannot be read or parsed.
"""

from __future__ import annotations

import argparse
import ast
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

FUNCTION_LIMIT = 60
CLASS_LIMIT = 300
DEFAULT_ROOTS = ("pyshade",)

_Definition = ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef


@dataclass(frozen=True)
class Offender:
    """One definition over its limit."""

    path: Path
    line: int  # where it starts: its first decorator, else its def/class line
    name: str  # qualified inside its module: Class.method, outer.<locals>.inner
    lines: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line} {self.name} {self.lines} lines"


def definitions(tree: ast.AST, prefix: str = "") -> Iterator[tuple[str, _Definition]]:
    """Every function, method and class in ``tree`` with its qualified name, nested ones
    included (``outer.<locals>.inner`` as Python's ``__qualname__`` spells it)."""
    for node in ast.iter_child_nodes(tree):
        if isinstance(node, _Definition):
            name = prefix + node.name
            yield name, node
            inner = ".<locals>." if not isinstance(node, ast.ClassDef) else "."
            yield from definitions(node, name + inner)
        else:
            yield from definitions(node, prefix)


def span(node: _Definition) -> tuple[int, int]:
    """(first line, line count): from the first decorator to ``end_lineno``, inclusive."""
    first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
    last = node.end_lineno if node.end_lineno is not None else node.lineno
    return first, last - first + 1


def offenders_in(path: Path, source: str, function_limit: int,
                 class_limit: int) -> list[Offender]:
    """The definitions of one module's ``source`` over their limits."""
    found = []
    for name, node in definitions(ast.parse(source, filename=str(path))):
        first, count = span(node)
        limit = class_limit if isinstance(node, ast.ClassDef) else function_limit
        if count > limit:
            found.append(Offender(path, first, name, count))
    return found


def python_files(roots: Sequence[Path]) -> list[Path]:
    """The ``.py`` files under each root (a root may be one file), sorted."""
    files: set[Path] = set()
    for root in roots:
        if root.is_file():
            files.add(root)
        elif root.is_dir():
            files.update(p for p in root.rglob("*.py") if ".venv" not in p.parts)
        else:
            raise FileNotFoundError(f"{root}: no such file or folder; pass folders or .py "
                                    "files (default: pyshade)")
    return sorted(files)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n", 1)[0])
    parser.add_argument("roots", type=Path, nargs="*", default=[Path(r) for r in DEFAULT_ROOTS],
                        help="folders or .py files to check (default: pyshade)")
    parser.add_argument("--function-limit", type=int, default=FUNCTION_LIMIT,
                        help=f"most lines a function or method may have (default "
                        f"{FUNCTION_LIMIT})")
    parser.add_argument("--class-limit", type=int, default=CLASS_LIMIT,
                        help=f"most lines a class may have (default {CLASS_LIMIT})")
    args = parser.parse_args(argv)
    try:
        found = [offender for path in python_files(args.roots)
                 for offender in offenders_in(path, path.read_text(encoding="utf-8"),
                                              args.function_limit, args.class_limit)]
    except (OSError, SyntaxError, UnicodeDecodeError) as exc:
        print(f"code_shape: error: {exc}", file=sys.stderr)
        return 2
    for offender in found:
        print(offender)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
