"""Run one GLSL function over arrays of inputs on the GPU and get NumPy arrays back.

Each argument's rows go up as raw 32-bit words in a uint texture (one row's words in
consecutive texels); the chosen stage fetches its row's words, builds the GLSL values,
calls the function and writes the result's words, then the out/inout parameters', as
raw uints again: to RGBA32UI render targets (fragment, the default), transform feedback
(vertex) or a storage buffer (compute). Nothing passes through blending, 8-bit targets or
a float conversion, so integers and booleans come back exact and floats bit for bit.
The types and their NumPy shapes: :mod:`.types`; samplers: :mod:`.textures`; where a
file is found: :mod:`.files`.

>>> import numpy as np
>>> from pyshade.compare.glsl_eval import run_glsl_function
>>> run_glsl_function("lighting/lambert.glsl", "lambert", "float",
...                   {"s": ("vec3", [[0.0, 1, 0]]), "m": ("vec3", [[0.0, 2, 0]])})
GlslResult([1.], dtype=float32)
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from ...errors import PyshadeError
from ...render.renderer import get_renderer
from ...variant.source import AssembledSource
from . import execute
from .files import assemble_file, resolve
from .source import MAX_FRAGMENT_WORDS, STAGES, Argument, evaluation_main, output_words
from .textures import SAMPLERS, GlslTexture, as_texture
from .types import GlslType, GlslTypeError, from_words, parse_type, to_words

COMPUTE_VERSION = "#version 430 core"


class GlslStageError(PyshadeError, RuntimeError):
    """A stage the context cannot run, or a function too large for the stage."""


class GlslResult(np.ndarray):  # type: ignore[type-arg]
    """The function's results, one per row, as a NumPy array (of the result type's dtype:
    float32, int32, uint32 or bool), and beside them:

    - ``stage``: the stage that ran it, "fragment", "vertex" or "compute";
    - ``outputs``: each ``out``/``inout`` parameter's values after the call, by name.
    """

    stage: str
    outputs: dict[str, npt.NDArray[Any]]

    def __array_finalize__(self, obj: object) -> None:
        self.stage = getattr(obj, "stage", "fragment")
        self.outputs = getattr(obj, "outputs", {})


def run_glsl_function(
    include: str | Path,
    function: str,
    returns: str,
    arguments: Mapping[str, tuple[str, Any]],
    *,
    defines: tuple[str, ...] = (),
    backend: str | None = None,
    call: str | None = None,
    stage: str = "fragment",
    near: str | Path | None = None,
) -> GlslResult:
    """Evaluate ``function(arguments...)`` from the shader file ``include`` per input row.

    ``arguments`` maps each parameter, in the function's order, to (GLSL type, values):
    any basic type or fixed-size array of one (shapes in :mod:`.types`: scalars (N,),
    vectors (N, K), matCxR (N, R, C) rows first), a sampler (``sampler2D``,
    ``samplerCube``, ``sampler2DShadow``) with a :class:`GlslTexture` or a bare image, or
    ``"out T"`` / ``"inout T"`` (an out parameter's values are None), whose values after
    the call are in the result's ``outputs``. ``returns`` is the result type ("void" for
    none). ``stage``: "fragment" (derivatives are defined there), "vertex" or "compute"
    (GL 4.3). ``include`` is a path, or a name looked for beside ``near`` (default: the
    calling file's folder), in the current folder, then in pyshade's ``shaders/``.

    ``call``, when given, is the GLSL expression evaluated instead, with each argument a
    local variable of its name: that is how a function taking or returning a struct is
    tested, its members passed as arguments, as
    ``"vertex_colored(Material(ambient, shininess, diffuse, specular, emission),
    color).diffuse"``.
    """
    if stage not in STAGES:
        raise GlslStageError(f"stage must be one of {list(STAGES)}, got {stage!r}")
    result = None if returns == "void" else parse_type(returns, "returns")
    parsed, words, count = _arguments(arguments)
    chunks = -(-output_words(result, parsed) // 4)
    if chunks == 0:
        raise GlslTypeError("the function returns nothing and has no out or inout "
                            "parameter: there is nothing to read back")
    if stage == "fragment" and chunks * 4 > MAX_FRAGMENT_WORDS:
        raise GlslStageError(
            f"one row writes {output_words(result, parsed)} words, more than the fragment "
            f"stage's {MAX_FRAGMENT_WORDS} (eight RGBA32UI targets); run it with "
            "stage='vertex' or stage='compute'")
    folder = Path(near) if near is not None else Path(sys._getframe(1).f_code.co_filename).parent
    renderer = get_renderer(backend)
    if stage == "compute" and renderer.ctx.version_code < 430:
        raise GlslStageError(
            f"stage='compute' needs OpenGL 4.3; the {renderer.backend} context is "
            f"{renderer.ctx.version_code / 100:.1f}: use stage='fragment' or 'vertex', or "
            "a backend with compute shaders (EGL on Mesa gives 4.5)")
    library = assemble_file(resolve(str(include), folder), defines,
                            COMPUTE_VERSION if stage == "compute" else None)
    main = evaluation_main(stage, function, result, parsed, call)
    origins = library.origins + tuple(("<evaluation>", n)
                                      for n in range(1, main.count("\n") + 1))
    source = AssembledSource(library.text + main, origins)
    with renderer.current():
        compiled = execute.program(renderer, stage, source, chunks)
        out = execute.run(renderer, stage, compiled, parsed, words, count, chunks)
    return _split(out, result, parsed, stage, count)


def _arguments(arguments: Mapping[str, tuple[str, Any]]
               ) -> tuple[list[Argument], dict[str, npt.NDArray[np.uint32]], int]:
    """Each argument parsed, the rows' words of those fetched, and the row count."""
    parsed: list[Argument] = []
    words: dict[str, npt.NDArray[np.uint32]] = {}
    count: int | None = None
    for name, (written, values) in arguments.items():
        what = f"argument {name!r}"
        qualifier, _, glsl_name = written.strip().rpartition(" ")
        qualifier = qualifier.strip() or "in"
        if qualifier not in ("in", "out", "inout"):
            raise GlslTypeError(f"{what}: {written!r}: the qualifier must be in, out or inout")
        if glsl_name in SAMPLERS:
            if qualifier != "in":
                raise GlslTypeError(f"{what}: a sampler cannot be {qualifier}")
            parsed.append(Argument(name, "in", None, glsl_name, as_texture(values, what)))
            continue
        argument = Argument(name, qualifier, parse_type(glsl_name, what))
        parsed.append(argument)
        if argument.fetched and argument.glsl is not None:
            rows = to_words(argument.glsl, values, what)
            if count is not None and rows.shape[0] != count:
                raise GlslTypeError(f"{what} has {rows.shape[0]} rows, expected {count}")
            count = rows.shape[0]
            words[name] = rows
    if not count:
        raise GlslTypeError("give at least one in or inout argument with at least one row")
    return parsed, words, count


def _split(out: npt.NDArray[np.uint32], result: GlslType | None, arguments: list[Argument],
           stage: str, count: int) -> GlslResult:
    """The result and the out/inout values from each row's words."""
    start = 0

    def take(glsl: GlslType) -> npt.NDArray[Any]:
        nonlocal start
        values = from_words(glsl, out[:, start:start + glsl.words])
        start += glsl.words
        return values

    value = take(result) if result is not None else np.zeros((count, 0), np.float32)
    outputs = {a.name: take(a.glsl) for a in arguments if a.returned and a.glsl is not None}
    wrapped = np.asarray(value).view(GlslResult)
    wrapped.stage = stage
    wrapped.outputs = outputs
    return wrapped


__all__ = ["GlslResult", "GlslStageError", "GlslTexture", "GlslTypeError", "run_glsl_function"]
