"""The ``pyshade`` argument parser: a usage mistake is one line on stderr, with the
closest flag, subcommand or choice suggested, and exit status 2 (argparse's own errors
print the whole usage block first, which hides the line that matters)."""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING, NoReturn

from ..errors import did_you_mean

if TYPE_CHECKING:
    from .options import Commands

_INVALID_CHOICE = re.compile(r"(?:invalid choice:|unknown command) '([^']*)' "
                             r"\(choose from (.*)\)")


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors; subcommand parsers are made of this class too."""

    def error(self, message: str) -> NoReturn:
        # "argument command: invalid choice" is argparse's way of saying this.
        message = message.replace("argument command: invalid choice:", "unknown command")
        choice = _INVALID_CHOICE.search(message)
        if choice:
            message += did_you_mean(choice.group(1), re.findall(r"'([^']*)'", choice.group(2)))
        self.exit(2, f"{self.prog}: error: {message} (see `{self.prog} --help`)\n")

    def unrecognized(self, extra: Sequence[str]) -> NoReturn:
        """Refuse ``extra`` arguments, each unknown flag with the closest of this parser's."""
        flags = [flag for action in self._actions for flag in action.option_strings]
        message = f"unrecognized arguments: {' '.join(extra)}"
        for arg in extra:
            flag = arg.split("=", 1)[0]
            hint = did_you_mean(flag, flags) if flag.startswith("-") else ""
            if hint:
                message += f"; {flag}:{hint.removeprefix(';')}"
        self.error(message)


def parse(parser: Parser, commands: Commands, argv: Sequence[str] | None) -> argparse.Namespace:
    """``argv`` (default ``sys.argv[1:]``) parsed; arguments no parser knows are refused by
    the subcommand's parser, so the suggestion comes from its flags."""
    args, extra = parser.parse_known_args(sys.argv[1:] if argv is None else argv)
    if extra:
        command = commands.choices.get(getattr(args, "command", None) or "", parser)
        (command if isinstance(command, Parser) else parser).unrecognized(extra)
    return args
