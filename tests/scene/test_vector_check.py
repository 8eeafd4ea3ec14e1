"""Vector.check's fast path for tuples of floats agrees with Vector.parse: the same values
pass, and every value that parse refuses is refused with parse's words."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyshade.errors import SceneError
from pyshade.scene.model.rules import RGB, VEC3, Vector

VALUES: list[object] = [
    (0.0, 1.0, -2.5), (1e12, -1e12, 0.0), (1e12 + 1e-3 * 1e12, 0.0, 0.0),
    (math.nan, 0.0, 0.0), (0.0, math.inf, 0.0), (0.0, 0.0, -math.inf), (-0.0, 0.0, 0.0),
    (-1e-300, 0.0, 0.0), (1e6, 1e6, 1e6), (1e6 + 1.0, 0.0, 0.0), (1, 2, 3), (1.0, 2.0),
    (1.0, 2.0, 3.0, 4.0), [1.0, 2.0, 3.0], np.array([1.0, 2.0, 3.0]),
    (np.float64(1.0), 2.0, 3.0), (True, 0.0, 0.0), ("1", 0.0, 0.0), None, 3.0,
]


def verdict(call: object, value: object) -> str | None:
    try:
        call("scene.toml", "camera.eye", value)  # type: ignore[operator]
    except SceneError as error:
        return str(error)
    return None


@pytest.mark.parametrize("rule", [VEC3, RGB, Vector(2), Vector(4, non_negative=True)],
                         ids=["vec3", "rgb", "vec2", "vec4>=0"])
@pytest.mark.parametrize("value", VALUES, ids=repr)
def test_check_says_what_parse_says(rule: Vector, value: object) -> None:
    assert verdict(rule.check, value) == verdict(rule.parse, value)


def test_the_cases_above_hold_both_verdicts() -> None:
    # The table is no use if everything passes or everything fails.
    outcomes = {verdict(VEC3.check, v) is None for v in VALUES}
    assert outcomes == {True, False}
