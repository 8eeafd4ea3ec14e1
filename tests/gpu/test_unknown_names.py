"""shader_source answers a misspelt shading model, specular model, alpha mode or light
type with one error naming the allowed values and the closest one, not a KeyError from a
lookup table."""

from __future__ import annotations

import pytest

from pyshade import shader_source
from pyshade.errors import UnknownNameError


@pytest.mark.parametrize(("field", "value", "guess", "allowed"), [
    ("shading", "phongg", "phong", "'wireframe', 'flat', 'gouraud', 'phong'"),
    ("specular_model", "blin", "blinn", "'phong', 'blinn'"),
    ("alpha_mode", "blnd", "blend", "'opaque', 'mask', 'blend'"),
])
def test_shader_source_names(field: str, value: str, guess: str, allowed: str) -> None:
    with pytest.raises(UnknownNameError) as caught:
        shader_source(**{field: value})
    assert str(caught.value) == (f"unknown {field} {value!r}; did you mean {guess!r}? "
                                 f"(allowed: {allowed})")


def test_shader_source_light_types() -> None:
    with pytest.raises(UnknownNameError, match=r"light type in light_types 'pont'; did you "
                       r"mean 'point'\? \(allowed: 'directional', 'point', 'spot'\)"):
        shader_source(light_types=("directional", "pont"))
