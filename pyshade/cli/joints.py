"""``--joint NAME=VALUE`` options of ``pyshade render ROBOT.urdf`` as a joint configuration."""

from __future__ import annotations

from ..errors import SceneError


def joint_values(options: list[str]) -> dict[str, float]:
    """{joint name: value} of the ``--joint`` options; a malformed one is an error naming
    it."""
    values: dict[str, float] = {}
    for option in options:
        name, sep, text = option.partition("=")
        try:
            if not sep or not name.strip():
                raise ValueError
            values[name.strip()] = float(text)
        except ValueError:
            raise SceneError("--joint", option, "is not NAME=VALUE with a number",
                             "e.g. --joint shoulder_pan_joint=0.5") from None
    return values
