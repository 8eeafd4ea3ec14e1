"""What the lighting itself costs on this rasteriser: pyshade's programs against bare ones.

    .venv/bin/python benchmarks/lighting_cost.py [--frames 30]

pyshade's Phong fragment stage (sphere 8k at 1024x1024) and Gouraud vertex stage (the
102k sphere at 256x256), both guarded (scale-first normalisation, zero-vector and halfway
rules), are swapped, in the same renderer and with the same vertex arrays, uniforms and
target, for a bare Blinn-Phong (GLSL normalize, dot, pow; no guards) and for a constant
colour. Median frame times, GPU work finished, with
and without back-face culling. This bounds what any rewrite of the equation could win:
the gap between bare and constant is the lighting's own cost on llvmpipe.
"""

from __future__ import annotations

import argparse
import statistics
import time

from pyshade.gpu.std140 import BINDINGS
from pyshade.plan import features_for
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, meshes
from pyshade.variant.source import variant_sources

BARE_FRAGMENT = """
void main() {
    vec3 n = normalize(v_normal);
    vec3 color = u_material.emission + u_global_ambient * u_material.ambient;
    for (int j = 0; j < PYSHADE_NUM_LIGHTS; ++j) {
        Light light = u_lights[j];
        vec3 s = normalize(light.direction);
        vec3 h = normalize(s + normalize(u_view_direction));
        float d = max(dot(n, s), 0.0);
        float sp = d > 0.0 ? pow(max(dot(n, h), 0.0), u_material.shininess) : 0.0;
        color += light.ambient * u_material.ambient + light.diffuse * u_material.diffuse * d
                 + light.specular * u_material.specular * sp;
    }
    out_color = vec4(color, u_alpha);
}
"""
CONSTANT_FRAGMENT = "void main() { out_color = vec4(u_material.diffuse, u_alpha); }\n"
BARE_VERTEX = """
void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    vec3 n = normalize(u_normal_matrix * in_normal);
    vec3 s = normalize(u_lights[0].direction);
    vec3 h = normalize(s + normalize(u_view_direction));
    float d = max(dot(n, s), 0.0);
    float sp = d > 0.0 ? pow(max(dot(n, h), 0.0), u_material.shininess) : 0.0;
    Light light = u_lights[0];
    v_color = u_material.emission + u_global_ambient * u_material.ambient
              + light.ambient * u_material.ambient + light.diffuse * u_material.diffuse * d
              + light.specular * u_material.specular * sp;
    gl_Position = u_view_projection * world;
}
"""
CONSTANT_VERTEX = """
void main() {
    v_color = u_material.diffuse;
    gl_Position = u_view_projection * (u_model * vec4(in_position, 1.0));
}
"""


def _scene(mesh: meshes.Mesh, size: tuple[int, int], shading: str, lights: int) -> Scene:
    camera = Camera(eye=(0.0, 0.0, 3.0), fov_y=45, near=0.5, far=10.0, size=size)
    directions = [(1.0, 1.0, 1.0), (-1.0, 0.5, 1.0), (0.0, -1.0, 1.0), (1.0, -0.5, 0.5),
                  (-0.5, 1.0, 0.2), (0.3, 0.2, 1.0), (-1.0, -1.0, 0.5), (0.8, 0.9, -0.2)]
    k = 1.0 / lights
    lit = tuple(Light("directional", direction=d, ambient=(0.1 * k,) * 3, diffuse=(k,) * 3,
                      specular=(k,) * 3) for d in directions[:lights])
    material = Material(diffuse=(0.8, 0.5, 0.3), specular=(0.5, 0.5, 0.5), shininess=32.0)
    return Scene(camera=camera, lights=lit, viewer="infinite",
                 objects=(SceneObject(mesh, material, shading=shading),))  # type: ignore[arg-type]


def _median_ms(renderer: Renderer, scene: Scene, frames: int) -> float:
    for _ in range(3):
        renderer.draw(scene)
    times = []
    for _ in range(frames):
        started = time.perf_counter()
        renderer.draw(scene)
        times.append(time.perf_counter() - started)
    return 1000 * statistics.median(times)


def _with_stage(renderer: Renderer, scene: Scene, stage: str, body: str | None,
                frames: int) -> float:
    """Frame time with one stage's main() replaced by ``body`` (None: pyshade's own)."""
    features = features_for(scene, scene.objects[0], "main")
    original = renderer.program(features)
    if body is None:
        return _median_ms(renderer, scene, frames)
    sources = {name: source.text for name, source in variant_sources(features).items()}
    sources[stage] = sources[stage][:sources[stage].index("void main()")] + body
    with renderer.current():
        program = renderer.ctx.program(**sources)  # type: ignore[arg-type]
        for block, binding in BINDINGS.items():
            if block in program:
                program[block].binding = binding
    programs, meshes = renderer.programs.cache, renderer.meshes.cache
    programs.take(features)  # the original stays alive, to be put back
    programs.add(features, program)
    meshes.clear()  # vertex arrays are per program: rebuild them
    try:
        return _median_ms(renderer, scene, frames)
    finally:
        programs.take(features)  # released below
        programs.add(features, original)
        meshes.clear()
        with renderer.current():
            program.release()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()
    renderer = Renderer("egl")
    sphere = meshes.sphere(1.0, (64, 64))
    cases = [("Phong fragment stage", "fragment_shader", "phong", sphere, (1024, 1024), 1,
              BARE_FRAGMENT, CONSTANT_FRAGMENT),
             ("Phong fragment stage", "fragment_shader", "phong", sphere, (256, 256), 8,
              BARE_FRAGMENT, CONSTANT_FRAGMENT),
             ("Gouraud vertex stage", "vertex_shader", "gouraud",
              meshes.sphere(1.0, (256, 200)), (256, 256), 1, BARE_VERTEX, CONSTANT_VERTEX)]
    print("| stage | scene | lights | culling | pyshade ms | bare Blinn-Phong ms | "
          "constant ms |")
    print("|---|---|---|---|---|---|---|")
    for name, stage, shading, mesh, size, lights, bare, constant in cases:
        scene = _scene(mesh, size, shading, lights)
        for cull in (False, True):
            renderer.cull_hidden_back_faces = cull
            times = [_with_stage(renderer, scene, stage, body, args.frames)
                     for body in (None, bare, constant)]
            print(f"| {name} | sphere {mesh.triangle_count // 1000}k, {size[0]}x{size[1]} | "
                  f"{lights} | {'yes' if cull else 'no'} | "
                  + " | ".join(f"{t:.2f}" for t in times) + " |")
        renderer.cull_hidden_back_faces = True


if __name__ == "__main__":
    main()
