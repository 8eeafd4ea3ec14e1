"""Every public function that takes a name answers a typo as the scene file does: one
pyshade error naming the allowed values, with the closest one suggested."""

from __future__ import annotations

import pickle

import pytest

from pyshade import get_renderer
from pyshade.errors import BackendError, PyshadeError, RenderError, UnknownNameError
from pyshade.outputs.encoding import check_encoding
from pyshade.scene.named_materials import MATERIAL_NAMES, named_material


def test_named_material_typo_lists_the_table_and_suggests() -> None:
    with pytest.raises(UnknownNameError) as caught:
        named_material("goldd")
    text = str(caught.value)
    assert text.startswith("unknown material 'goldd'; did you mean 'gold'? (allowed: ")
    assert all(repr(name) in text for name in MATERIAL_NAMES)
    assert isinstance(caught.value, PyshadeError) and isinstance(caught.value, KeyError)


def test_a_name_far_from_every_allowed_one_gets_no_guess() -> None:
    with pytest.raises(UnknownNameError, match=r"^unknown material 'zzzz' \(allowed: "):
        named_material("zzzz")


def test_the_error_survives_pickling_for_batch_workers() -> None:
    with pytest.raises(UnknownNameError) as caught:
        named_material("brasss")
    again = pickle.loads(pickle.dumps(caught.value))
    assert str(again) == str(caught.value) and "did you mean 'brass'?" in str(again)


def test_the_other_named_arguments_suggest_too() -> None:
    with pytest.raises(BackendError, match=r"did you mean 'osmesa'\?"):
        get_renderer("osmesaa")
    with pytest.raises(RenderError, match=r"did you mean 'srgb'\?"):
        check_encoding("srbg")
