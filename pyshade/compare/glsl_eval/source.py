"""The evaluation shader around the function under test, for each stage.

Every stage runs the same body for one row: fetch the row's words of each argument from
its uint texture (argument ``NAME`` in sampler ``u_arg_NAME``, ``texels`` texels per row,
``row_width`` rows per texture line), build the GLSL values, call the function and
flatten the result, then the ``out``/``inout`` parameters, into uvec4s of raw words.

- fragment: one pixel per row of a full-screen triangle, the words to up to eight
  RGBA32UI colour attachments (32 words a row);
- vertex: one point per row (gl_VertexID), the words captured by transform feedback;
- compute: one invocation per row, the words to a shader storage buffer (GL 4.3).
"""

from __future__ import annotations

from dataclasses import dataclass

from .textures import GlslTexture
from .types import GlslType, construct, flatten

STAGES = ("fragment", "vertex", "compute")
MAX_FRAGMENT_WORDS = 32  # eight RGBA32UI colour attachments
COMPUTE_GROUP = 64
FULL_SCREEN_VERTEX = """#version 330 core
void main() {
    // One triangle that covers the whole viewport.
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
"""


@dataclass(frozen=True)
class Argument:
    """One parameter of the function under test: ``qualifier`` in, out or inout; a value
    type (``glsl``) or a sampler (``sampler``, with its ``texture``)."""

    name: str
    qualifier: str
    glsl: GlslType | None
    sampler: str | None = None
    texture: GlslTexture | None = None

    @property
    def fetched(self) -> bool:
        return self.glsl is not None and self.qualifier != "out"

    @property
    def returned(self) -> bool:
        return self.glsl is not None and self.qualifier != "in"

    def texels(self) -> int:
        return -(-self.glsl.words // 4) if self.glsl else 0


def output_words(result: GlslType | None, arguments: list[Argument]) -> int:
    """How many words one row writes: the result's, then each out/inout parameter's."""
    own = result.words if result else 0
    return own + sum(a.glsl.words for a in arguments if a.returned and a.glsl)


def evaluation_main(stage: str, function: str, result: GlslType | None,
                    arguments: list[Argument], call: str | None) -> str:
    """The declarations and main() appended to the library text for ``stage``."""
    local = (lambda name: name) if call is not None else (lambda name: f"a_{name}")
    declarations = []
    body = []
    for arg in arguments:
        if arg.sampler is not None:
            declarations.append(f"uniform {arg.sampler} {local(arg.name)};")
            continue
        assert arg.glsl is not None
        if not arg.fetched:
            body.append(f"    {_declared(arg.glsl, local(arg.name))};")
            continue
        declarations.append(f"uniform usampler2D u_arg_{arg.name};")
        texels = arg.texels()
        for t in range(texels):
            body.append(f"    uvec4 w_{arg.name}_{t} = texelFetch(u_arg_{arg.name}, "
                        f"ivec2(base.x * {texels} + {t}, base.y), 0);")
        fetched = [f"w_{arg.name}_{i // 4}.{'xyzw'[i % 4]}" for i in range(arg.glsl.words)]
        body.append(f"    {_declared(arg.glsl, local(arg.name))} = "
                    f"{construct(arg.glsl, fetched)};")
    expression = call if call is not None else \
        f"{function}({', '.join(local(a.name) for a in arguments)})"
    words: list[str] = []
    if result is None:
        body.append(f"    {expression};")
    else:
        body.append(f"    {_declared(result, 'pyshade_result')} = {expression};")
        words += flatten(result, "pyshade_result")
    for arg in arguments:
        if arg.returned and arg.glsl is not None:
            words += flatten(arg.glsl, local(arg.name))
    words += ["0u"] * (-len(words) % 4)
    chunks = [f"uvec4({', '.join(words[i:i + 4])})" for i in range(0, len(words), 4)]
    return _STAGE_MAIN[stage](declarations, body, chunks)


def _declared(glsl: GlslType, name: str) -> str:
    return f"{glsl.element} {name}[{glsl.array}]" if glsl.array is not None \
        else f"{glsl.element} {name}"


def _fragment(declarations: list[str], body: list[str], chunks: list[str]) -> str:
    outs = [f"layout(location = {k}) out uvec4 out_{k};" for k in range(len(chunks))]
    stores = [f"    out_{k} = {chunk};" for k, chunk in enumerate(chunks)]
    return "\n".join([*declarations, *outs, "void main() {",
                      "    ivec2 base = ivec2(gl_FragCoord.xy);", *body, *stores, "}", ""])


def _vertex(declarations: list[str], body: list[str], chunks: list[str]) -> str:
    outs = [f"flat out uvec4 out_{k};" for k in range(len(chunks))]
    stores = [f"    out_{k} = {chunk};" for k, chunk in enumerate(chunks)]
    return "\n".join([*declarations, "uniform int u_row_width;", *outs, "void main() {",
                      "    ivec2 base = ivec2(gl_VertexID % u_row_width, "
                      "gl_VertexID / u_row_width);", *body, *stores,
                      "    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);", "}", ""])


def _compute(declarations: list[str], body: list[str], chunks: list[str]) -> str:
    stores = [f"    results[row * {len(chunks)} + {k}] = {chunk};"
              for k, chunk in enumerate(chunks)]
    return "\n".join([
        f"layout(local_size_x = {COMPUTE_GROUP}) in;", *declarations,
        "uniform int u_row_width;", "uniform int u_rows;", "uniform int u_row_stride;",
        "layout(std430, binding = 0) buffer Results { uvec4 results[]; };",
        "void main() {",
        "    int row = int(gl_GlobalInvocationID.y) * u_row_stride + "
        "int(gl_GlobalInvocationID.x);",
        "    if (row >= u_rows) return;",
        "    ivec2 base = ivec2(row % u_row_width, row / u_row_width);",
        *body, *stores, "}", ""])


_STAGE_MAIN = {"fragment": _fragment, "vertex": _vertex, "compute": _compute}
