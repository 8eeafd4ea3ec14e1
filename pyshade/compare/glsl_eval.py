"""Run one GLSL function over arrays of inputs on the GPU and get a NumPy array back.

Each argument array is uploaded as a float32 texture, one element per texel; a full-screen
triangle runs a fragment shader that fetches the arguments for its pixel, calls the
function and writes the result to a float32 render target. The values are the GPU's own
float32 results, untouched by blending or 8-bit conversion.

>>> import numpy as np
>>> from pyshade.compare.glsl_eval import run_glsl_function
>>> run_glsl_function("lighting/lambert.glsl", "lambert", "float",
...                   {"s": ("vec3", [[0.0, 1, 0]]), "m": ("vec3", [[0.0, 2, 0]])})
array([1.], dtype=float32)
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import moderngl
import numpy as np
import numpy.typing as npt

from ..gpu import gl_state
from ..gpu.registry import Cache
from ..render.renderer import Renderer, get_renderer
from ..variant.source import AssembledSource, assemble, compile_program

_COMPONENTS = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}
_SWIZZLE = {1: ".x", 2: ".xy", 3: ".xyz", 4: ""}
_VERTEX = """#version 330 core
void main() {
    // One triangle that covers the whole viewport.
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
"""


# Compiled evaluation programs by fragment source, in a cache of the renderer's registry:
# released with the renderer and counted in its live_objects (oldest evicted past 64).
_MAX_PROGRAMS = 64


def _release(program: moderngl.Program) -> None:
    program.release()


def _programs(renderer: Renderer) -> Cache[str, moderngl.Program]:
    return renderer.caches.ensure(
        "glsl_eval_programs", lambda: Cache("glsl_eval_programs", _release, policy="fifo",
                                            limit=_MAX_PROGRAMS))


def _program(renderer: Renderer, fragment: AssembledSource) -> moderngl.Program:
    def compile_fragment() -> moderngl.Program:
        vertex = AssembledSource(_VERTEX, ())
        return compile_program(renderer.ctx, {"vertex_shader": vertex,
                                              "fragment_shader": fragment})

    return _programs(renderer).use_or_add(fragment.text, compile_fragment)


def run_glsl_function(
    include: str,
    function: str,
    returns: str,
    arguments: Mapping[str, tuple[str, npt.ArrayLike]],
    *,
    defines: tuple[str, ...] = (),
    backend: str | None = None,
    call: str | None = None,
) -> npt.NDArray[np.float32]:
    """Evaluate ``function(arguments...)`` from the shader file ``include`` per input row.

    ``arguments`` maps each parameter, in the function's order, to (GLSL type, array);
    arrays have shape (N,) for float or (N, k) for veck. Returns (N,) or (N, k) float32.
    ``call``, when given, is the GLSL expression evaluated instead, with each argument a
    local variable of its name: a function taking or returning a struct is called as
    ``"vertex_colored(Material(ambient, shininess, diffuse, specular, emission),
    color).diffuse"``.
    """
    if returns not in _COMPONENTS:
        raise ValueError(f"returns must be one of {sorted(_COMPONENTS)}, got {returns!r}")
    columns = _argument_columns(arguments)
    fragment = _evaluation_source(include, function, returns, arguments, defines, call)
    renderer = get_renderer(backend)
    with renderer.current():
        out = _evaluate(renderer, _program(renderer, fragment), list(arguments), columns)
    values = out.reshape(-1, 4)[:len(columns[0]), : _COMPONENTS[returns]].copy()
    return values[:, 0] if returns == "float" else values


def _argument_columns(arguments: Mapping[str, tuple[str, npt.ArrayLike]]
                      ) -> list[npt.NDArray[np.float32]]:
    """Each argument as an (N, components) float32 array; every argument has N rows,
    N at least 1."""
    columns: list[npt.NDArray[np.float32]] = []
    for name, (glsl_type, values) in arguments.items():
        if glsl_type not in _COMPONENTS:
            raise ValueError(f"argument {name!r}: type must be one of {sorted(_COMPONENTS)}")
        array = np.asarray(values, dtype=np.float32).reshape(-1, _COMPONENTS[glsl_type])
        if columns and array.shape[0] != columns[0].shape[0]:
            raise ValueError(f"argument {name!r} has {array.shape[0]} rows, expected "
                             f"{columns[0].shape[0]}")
        columns.append(array)
    if not columns or columns[0].shape[0] == 0:
        raise ValueError("give at least one argument with at least one row")
    return columns


def _evaluation_source(include: str, function: str, returns: str,
                       arguments: Mapping[str, tuple[str, npt.ArrayLike]],
                       defines: tuple[str, ...], call: str | None = None) -> AssembledSource:
    """The fragment shader: ``include``'s library, then a main that fetches each argument
    from its texture (sampler ``u_arg_NAME``) at the pixel's texel, calls ``function`` (or
    evaluates ``call`` over the arguments as locals) and writes the result widened to a
    vec4."""
    samplers = "\n".join(f"uniform sampler2D u_arg_{name};" for name in arguments)
    fetched = {name: f"texelFetch(u_arg_{name}, texel, 0){_SWIZZLE[_COMPONENTS[t]]}"
               for name, (t, _) in arguments.items()}
    locals_ = ""
    if call is None:
        call = f"{function}({', '.join(fetched.values())})"
    else:
        locals_ = "".join(f"    {t} {name} = {fetched[name]};\n"
                          for name, (t, _) in arguments.items())
    widen = {"float": "vec4({}, 0.0, 0.0, 0.0)", "vec2": "vec4({}, 0.0, 0.0)",
             "vec3": "vec4({}, 0.0)", "vec4": "{}"}[returns]
    main = (f"{samplers}\nlayout(location = 0) out vec4 out_value;\n"
            "void main() {\n    ivec2 texel = ivec2(gl_FragCoord.xy);\n"
            f"{locals_}    out_value = {widen.format(call)};\n}}\n")
    library = assemble(include, defines)
    return AssembledSource(library.text + main, library.origins)


def _evaluate(renderer: Renderer, program: moderngl.Program, names: list[str],
              columns: list[npt.NDArray[np.float32]]) -> npt.NDArray[np.float32]:
    """Upload each column as a float32 texture (rows of at most 1024 texels), draw one
    full-screen triangle into a float32 target and read it back: (texels * 4,) float32,
    the first N texels the results. Every GL object made here is released."""
    ctx = renderer.ctx
    count = columns[0].shape[0]
    width = min(count, 1024)
    height = math.ceil(count / width)
    resources: list[moderngl.Texture | moderngl.Framebuffer | moderngl.VertexArray] = []
    try:
        for unit, (name, array) in enumerate(zip(names, columns, strict=True)):
            padded = np.zeros((width * height, 4), np.float32)
            padded[:count, : array.shape[1]] = array
            texture = ctx.texture((width, height), 4, padded.tobytes(), dtype="f4")
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            resources.append(texture)
            texture.use(unit)
            member = program.get(f"u_arg_{name}", None)
            if isinstance(member, moderngl.Uniform):
                member.value = unit
        target = ctx.texture((width, height), 4, dtype="f4")
        framebuffer = ctx.framebuffer(color_attachments=[target])
        vao = ctx.vertex_array(program, [])
        resources += [target, framebuffer, vao]
        state = renderer.gl_state
        with gl_state.drawing_into(ctx, framebuffer, (0, 0, width, height)), \
                state.flag(moderngl.DEPTH_TEST, False), state.flag(moderngl.BLEND, False):
            vao.render(moderngl.TRIANGLES, vertices=3)
        return np.frombuffer(framebuffer.read(components=4, dtype="f4"), np.float32)
    finally:
        for resource in reversed(resources):
            resource.release()
