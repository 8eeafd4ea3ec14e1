"""Command-line mistakes are one line on stderr with status 2, naming the closest flag,
subcommand or choice: not argparse's usage block."""

from __future__ import annotations

import pytest

from pyshade.cli import main


def _error(argv: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1, captured.err
    assert "usage:" not in captured.err
    return captured.err


def test_a_misspelt_flag_gets_the_closest_one(capsys: pytest.CaptureFixture[str]) -> None:
    err = _error(["render", "s.toml", "-o", "o.png", "--sise", "80x60"], capsys)
    assert err.startswith("pyshade render: error: unrecognized arguments: --sise 80x60; "
                          "--sise: did you mean '--size'?")
    assert err.rstrip().endswith("(see `pyshade render --help`)")


def test_each_misspelt_flag_is_named(capsys: pytest.CaptureFixture[str]) -> None:
    err = _error(["bench", "s.toml", "--runds=2", "--bakend", "egl"], capsys)
    assert "--runds: did you mean '--rounds'?" in err
    assert "--bakend: did you mean '--backend'?" in err


def test_a_misspelt_subcommand(capsys: pytest.CaptureFixture[str]) -> None:
    err = _error(["rendr", "s.toml"], capsys)
    assert err.startswith("pyshade: error: unknown command 'rendr' (choose from 'render', ")
    assert "did you mean 'render'?" in err


def test_a_misspelt_choice(capsys: pytest.CaptureFixture[str]) -> None:
    err = _error(["render", "s.toml", "-o", "o.png", "--shading", "flt"], capsys)
    assert "argument --shading: invalid choice: 'flt'" in err and "did you mean 'flat'?" in err


def test_other_usage_errors_are_one_line_too(capsys: pytest.CaptureFixture[str]) -> None:
    assert "the following arguments are required: scene" in _error(["render"], capsys)
    assert "'big' is not WIDTHxHEIGHT" in _error(["render", "s.toml", "--size", "big"], capsys)
    assert "did you mean" not in _error(["render", "s.toml", "--zzzzzzzz"], capsys)
