"""scripts/code_shape.py, the code-shape checker, on small sources written here: where a
definition starts and ends, the limits' edges, nesting, and its exit status."""

from __future__ import annotations

from pathlib import Path

import pytest

from ..conftest import ROOT
from ..support.scripts import load_script

code_shape = load_script("scripts/code_shape.py", "code_shape")


def _function(name: str, lines: int, decorators: int = 0, indent: str = "") -> str:
    """Source of a function of exactly ``lines`` lines, its decorators included."""
    body = lines - 1 - decorators - 1  # the def line and a docstring line
    assert body >= 1
    return "".join([*(f"{indent}@staticmethod\n" for _ in range(decorators)),
                     f"{indent}def {name}() -> None:\n", f'{indent}    """Doc."""\n',
                     *(f"{indent}    x = {i}\n" for i in range(body))])


def _offenders(source: str, path: str = "m.py") -> list[str]:
    return [str(o) for o in code_shape.offenders_in(Path(path), source, 60, 300)]


def test_a_function_of_60_lines_passes_and_one_of_61_is_listed() -> None:
    source = _function("short", 60) + "\n\n" + _function("long", 61)
    assert _offenders(source) == ["m.py:63 long 61 lines"]  # after 60 lines and 2 blank


def test_decorators_count_and_the_offender_starts_at_the_first_one() -> None:
    source = "class Holder:\n" + _function("method", 61, decorators=2, indent="    ")
    assert _offenders(source) == ["m.py:2 Holder.method 61 lines"]
    assert _offenders("class Holder:\n" + _function("method", 60, decorators=2,
                                                        indent="    ")) == []


def test_nested_functions_and_classes_are_measured_on_their_own() -> None:
    inner = _function("inner", 61, indent="    ")
    source = "def outer() -> None:\n" + inner + "    inner()\n"
    assert _offenders(source) == ["m.py:1 outer 63 lines", "m.py:2 outer.<locals>.inner 61 lines"]
    big = "class Big:\n" + "".join(_function(f"m{i}", 30, indent="    ") for i in range(10))
    assert _offenders(big) == ["m.py:1 Big 301 lines"]


def test_the_command_prints_one_line_each_and_exits_1(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]
                                                      ) -> None:
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg/ok.py").write_text(_function("fine", 10))
    assert code_shape.main([str(tmp_path / "pkg")]) == 0
    assert capsys.readouterr().out == ""
    (tmp_path / "pkg/long.py").write_text(_function("long", 70))
    assert code_shape.main([str(tmp_path / "pkg"), "--function-limit", "80"]) == 0
    assert code_shape.main([str(tmp_path / "pkg")]) == 1
    assert capsys.readouterr().out == f"{tmp_path / 'pkg/long.py'}:1 long 70 lines\n"
    assert code_shape.main([str(tmp_path / "missing")]) == 2
    assert "no such file or folder" in capsys.readouterr().err


def test_pyshade_has_no_function_over_60_lines_and_no_class_over_300() -> None:
    # The rule the package is held to: a reader can hold any definition on one screen.
    found = [str(o) for path in code_shape.python_files([ROOT / "pyshade"])
             for o in code_shape.offenders_in(path, path.read_text(), 60, 300)]
    assert found == [], "split these by concern:\n" + "\n".join(found)
