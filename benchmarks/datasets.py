"""Dataset rendering speed: views per second of an orbit, pyshade against pyrender.

    .venv/bin/pip install -e '.[dev,peers]'      # pyrender (optional extra)
    .venv/bin/python benchmarks/datasets.py [--views 60] [--rounds 3] [--markdown F]
    .venv/bin/python benchmarks/datasets.py --profile 200     # where a view's time goes
    .venv/bin/python benchmarks/datasets.py --ratios --views 40 --rounds 5   # planes' cost

A UV sphere of 8,064 or 101,888 triangles, one directional light, seen by an orbit of
cameras at 128 x 128 and 512 x 512; each view's outputs read back into NumPy arrays:
colour; colour + metric depth; colour + depth + object mask + normal. Renderers:

- pyshade gouraud / phong: ``Renderer.iter_views`` (double-buffered targets: view k - 1
  read while view k is drawn); on the 8k mesh also with ``pipelined=False`` (each view
  read back before the next is drawn) and ``atlas=16`` (16 views drawn into the 4 x 4
  tiles of one target, read back at once);
- floor: the same mesh drawn with a constant-colour fragment stage into the same
  attachments (pyshade.gpu.plan_target.PlanTarget) and read back the same way, one uniform and
  one draw per view, back faces culled as pyshade culls a closed mesh's hidden ones:
  what a view costs with no lighting and no per-view Python beyond the minimum;
- pyrender: ``OffscreenRenderer.render`` per view (it always returns colour and depth;
  its mask is a second, segmentation pass; it has no normal output).

Every (renderer, mesh, size) runs in its own fresh process, the renderers alternating
within each round; the table gives medians over rounds. Workers: 1 and 2 processes
rendering the 8k sphere's colour + depth at 128 x 128 at the same time (each its share of
the views), views/s over the wall time from a common start.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")  # pyrender's GL platform, before import
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUTPUT_SETS: dict[str, tuple[str, ...]] = {
    "colour": ("color",),
    "colour + depth": ("color", "depth"),
    "colour + depth + mask + normal": ("color", "depth", "mask", "normal"),
}
MESHES = {"8k": (64, 64), "100k": (256, 200)}  # sphere segments: 8,064 and 101,888 triangles
SIZES = (128, 512)
RENDERERS = ("pyshade gouraud", "pyshade phong", "floor", "pyrender")
WARMUP = 3
ATLAS = 16  # views per atlas (4 x 4 tiles) in the atlas variant


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return f"{os.cpu_count()}-core {line.split(':', 1)[1].strip()}"
    except OSError:
        pass
    return f"{os.cpu_count()}-core {platform.processor() or platform.machine()}"


def scene_and_cameras(mesh: str, size: int, views: int) -> tuple[object, list[object]]:
    from pyshade.batch import turntable
    from pyshade.scene import Camera, Light, Material, Scene, SceneObject, meshes

    sphere = meshes.sphere(1.0, MESHES[mesh])
    material = Material(diffuse=(0.8, 0.5, 0.3), ambient=(0.8, 0.5, 0.3),
                        specular=(0.5, 0.5, 0.5), shininess=32.0)
    camera = Camera(eye=(0.0, 0.8, 3.0), fov_y=45, near=0.5, far=10.0, size=(size, size))
    scene = Scene(camera=camera, lights=(Light("directional", direction=(1.0, 1.0, 1.0)),),
                  objects=(SceneObject(sphere, material),), background=(0.0, 0.0, 0.0, 1.0))
    cameras = [replace(s.camera, name=f"view{i:04d}") for i, s in
               enumerate(turntable(scene, views))]
    return scene, cameras


# ---------------------------------------------------------------------- one renderer
def time_pyshade(shading: str, mesh: str, size: int, views: int, pipelined: bool = True,
                 atlas: int = 0) -> dict[str, float]:
    from pyshade.render import Renderer

    scene, cameras = scene_and_cameras(mesh, size, views)
    scene = replace(scene, objects=tuple(replace(o, shading=shading)  # type: ignore[attr-defined]
                                         for o in scene.objects))  # type: ignore[attr-defined]
    renderer = Renderer("egl")
    rates = {}
    for label, outputs in OUTPUT_SETS.items():
        list(renderer.iter_views(scene, cameras[:WARMUP], outputs=outputs))  # compile, allocate
        started = time.perf_counter()
        for frame in renderer.iter_views(scene, cameras, outputs=outputs, pipelined=pipelined,
                                         atlas=atlas):
            frame.outputs["color"].shape  # noqa: B018 - each frame is complete here
        rates[label] = views / (time.perf_counter() - started)
    return rates


class FloorRenderer:
    """Constant colour into pyshade's plan attachments, read back by PlanTarget.read."""

    def __init__(self, size: int, mesh: str) -> None:
        import moderngl

        from pyshade.gpu.context import get_context
        from pyshade.scene import meshes

        self.ctx, _ = get_context("egl")
        self.ctx.__enter__()
        self.size, self.moderngl = size, moderngl
        sphere = meshes.sphere(1.0, MESHES[mesh])
        self.programs: dict[tuple[str, ...], object] = {}
        vbo = self.ctx.buffer(np.hstack([sphere.positions, sphere.normals]).astype(
            np.float32).tobytes())
        self.vbo, self.ibo = vbo, self.ctx.buffer(sphere.faces.tobytes())
        self.vaos: dict[tuple[str, ...], object] = {}

    def program(self, data: tuple[str, ...]) -> tuple[object, object]:
        if data not in self.programs:
            outs = {"depth": "out float o_depth;", "normal": "out vec4 o_normal;",
                    "mask": "out float o_mask;"}
            writes = {"depth": "o_depth = dot(v_position - u_eye, u_forward);",
                      "normal": "o_normal = vec4(normalize(v_normal), 0.0);",
                      "mask": "o_mask = 1.0;"}
            declarations = "\n".join(f"layout(location = {i}) {outs[n]}"
                                     for i, n in enumerate(data, start=1))
            program = self.ctx.program(
                vertex_shader="#version 330 core\nin vec3 in_position;\nin vec3 in_normal;\n"
                "uniform mat4 u_mvp;\nout vec3 v_position;\nout vec3 v_normal;\n"
                "void main() { v_position = in_position; v_normal = in_normal;\n"
                "  gl_Position = u_mvp * vec4(in_position, 1.0); }\n",
                fragment_shader="#version 330 core\nin vec3 v_position;\nin vec3 v_normal;\n"
                "uniform vec3 u_eye;\nuniform vec3 u_forward;\n"
                "layout(location = 0) out vec4 o_color;\n" + declarations + "\n"
                "void main() { o_color = vec4(0.8, 0.5, 0.3, 1.0);\n"
                + "\n".join(writes[n] for n in data) + "\n}\n")
            names = ["in_position"] + (["in_normal"] if "in_normal" in program else [])
            layout = "3f 3f" if len(names) == 2 else "3f 12x"
            self.programs[data] = program
            self.vaos[data] = self.ctx.vertex_array(program, [(self.vbo, layout, *names)],
                                                    index_buffer=self.ibo, index_element_size=4)
        return self.programs[data], self.vaos[data]

    def views(self, cameras: list[object], outputs: tuple[str, ...]) -> None:
        from pyshade.gpu.plan_target import PlanTarget
        from pyshade.plan.outputs import OutputPlan, PlanKey

        plan = OutputPlan.of(set(outputs))
        target = getattr(self, "targets", {}).get(plan.data)
        if target is None:
            target = PlanTarget.create(self.ctx, PlanKey(self.size, self.size, "uint8", 0,
                                                         plan.data))
            self.targets = {**getattr(self, "targets", {}), plan.data: target}
        program, vao = self.program(plan.data)
        ctx, mgl = self.ctx, self.moderngl
        for camera in cameras:
            matrix = camera.projection_matrix() @ camera.view_matrix()  # type: ignore[attr-defined]
            program["u_mvp"].write(np.ascontiguousarray(matrix.T, np.float32).tobytes())  # type: ignore[index]
            if "u_eye" in program:  # type: ignore[operator]
                program["u_eye"].value = tuple(camera.eye)  # type: ignore[index,attr-defined]
                program["u_forward"].value = tuple(camera.forward())  # type: ignore[index,attr-defined]
            target.framebuffer.use()
            target.framebuffer.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
            ctx.enable(mgl.DEPTH_TEST | mgl.CULL_FACE)
            vao.render(mgl.TRIANGLES)  # type: ignore[attr-defined]
            target.read(plan)


def time_floor(mesh: str, size: int, views: int) -> dict[str, float]:
    _, cameras = scene_and_cameras(mesh, size, views)
    floor = FloorRenderer(size, mesh)
    rates = {}
    for label, outputs in OUTPUT_SETS.items():
        floor.views(cameras[:WARMUP], outputs)
        started = time.perf_counter()
        floor.views(cameras, outputs)
        rates[label] = views / (time.perf_counter() - started)
    return rates


def time_pyrender(mesh: str, size: int, views: int) -> dict[str, float]:
    import pyrender
    import trimesh

    scene, cameras = scene_and_cameras(mesh, size, views)
    sphere = scene.objects[0].mesh  # type: ignore[attr-defined]
    shape = trimesh.Trimesh(sphere.positions, sphere.faces, vertex_normals=sphere.normals,
                            process=False)
    material = pyrender.MetallicRoughnessMaterial(baseColorFactor=(0.8, 0.5, 0.3, 1.0))
    world = pyrender.Scene(ambient_light=(0.1, 0.1, 0.1), bg_color=(0.0, 0.0, 0.0, 1.0))
    node = world.add(pyrender.Mesh.from_trimesh(shape, material=material, smooth=True))
    camera_node = world.add(pyrender.PerspectiveCamera(yfov=np.radians(45), znear=0.5,
                                                       zfar=10.0, aspectRatio=1.0))
    light_pose = np.eye(4)
    z = np.array([1.0, 1.0, 1.0]) / np.sqrt(3.0)
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    light_pose[:3, :3] = np.stack([x, np.cross(z, x), z], axis=1)
    world.add(pyrender.DirectionalLight(intensity=3.0), pose=light_pose)
    offscreen = pyrender.OffscreenRenderer(size, size)
    poses = [np.linalg.inv(c.view_matrix()) for c in cameras]  # type: ignore[attr-defined]

    def run(label: str, count: int) -> None:
        for pose in poses[:count]:
            world.set_pose(camera_node, pose)
            offscreen.render(world)  # returns colour and metric depth, always
            if "mask" in label:
                offscreen.render(world, flags=pyrender.RenderFlags.SEG,
                                 seg_node_map={node: (255, 255, 255)})

    rates = {}
    for label in OUTPUT_SETS:
        run(label, WARMUP)
        started = time.perf_counter()
        run(label, views)
        rates[label] = views / (time.perf_counter() - started)
    offscreen.delete()
    return rates


def profile(views: int, shading: str = "gouraud") -> str:
    """cProfile of ``views`` colour + depth views (8k sphere, 128 x 128): the share of
    time in GL calls (readback, which waits for the frame, and the draw call) and the
    Python functions that take the rest."""
    import cProfile
    import pstats

    from pyshade.render import Renderer

    scene, cameras = scene_and_cameras("8k", 128, views)
    scene = replace(scene, objects=tuple(replace(o, shading=shading)  # type: ignore[attr-defined]
                                         for o in scene.objects))  # type: ignore[attr-defined]
    renderer = Renderer("egl")
    list(renderer.iter_views(scene, cameras[:WARMUP], outputs=("color", "depth")))
    profiler = cProfile.Profile()
    started = time.perf_counter()
    profiler.enable()
    for _ in renderer.iter_views(scene, cameras, outputs=("color", "depth")):
        pass
    profiler.disable()
    wall = time.perf_counter() - started
    stats = pstats.Stats(profiler).stats  # type: ignore[attr-defined]
    own = {f"{Path(file).name}:{line}({name})" if file != "~" else name: tottime
           for (file, line, name), (_, _, tottime, _, _) in stats.items()}
    total = sum(own.values())
    gl = {"glReadPixels (waits for the frame)": sum(v for k, v in own.items()
                                                    if "'read_into' of 'mgl.Framebuffer'" in k),
          "draw call (vertex stage, binning)": sum(v for k, v in own.items()
                                                   if "'render' of 'mgl.VertexArray'" in k)}
    python = total - sum(gl.values())
    lines = [f"{views} views in {wall:.2f} s with the profiler on ({views / wall:.0f} views/s; "
             f"{1000 * wall / views:.1f} ms a view):", "",
             "| where | share | ms a view |", "|---|---|---|"]
    for label, seconds in (*gl.items(), ("Python (everything else)", python)):
        lines.append(f"| {label} | {100 * seconds / total:.0f} % | "
                     f"{1000 * seconds / views:.2f} |")
    lines += ["", "The Python share's largest parts (own time):", ""]
    mgl_calls = ("'read_into' of 'mgl.Framebuffer'", "'render' of 'mgl.VertexArray'")
    ranked = sorted(((v, k) for k, v in own.items() if not any(c in k for c in mgl_calls)),
                    reverse=True)
    lines += [f"- {k}: {1000 * v / views:.3f} ms a view" for v, k in ranked[:10]]
    return "\n".join(lines)


def output_ratios(views: int, rounds: int) -> str:
    """Each output set's time a view over colour alone's, in one process with the sets
    alternating (so load drifts hit all alike): the cost of the extra planes alone."""
    from pyshade.render import Renderer

    renderer = Renderer("egl")
    lines = ["| mesh | size | shading | colour ms | colour + depth | "
             "colour + depth + mask + normal |", "|---|---|---|---|---|---|"]
    for mesh, size in (("8k", 128), ("8k", 512)):
        for shading in ("gouraud", "phong"):
            scene, cameras = scene_and_cameras(mesh, size, views)
            scene = replace(scene, objects=tuple(  # type: ignore[attr-defined]
                replace(o, shading=shading) for o in scene.objects))  # type: ignore[attr-defined]
            times: dict[str, list[float]] = {label: [] for label in OUTPUT_SETS}
            for outputs in OUTPUT_SETS.values():
                list(renderer.iter_views(scene, cameras[:WARMUP], outputs=outputs))
            for _ in range(rounds):
                for label, outputs in OUTPUT_SETS.items():
                    started = time.perf_counter()
                    for _frame in renderer.iter_views(scene, cameras, outputs=outputs):
                        pass
                    times[label].append((time.perf_counter() - started) / views)
            base = statistics.median(times["colour"])
            cells = [f"{statistics.median(times[label]) / base:.2f}x"
                     for label in list(OUTPUT_SETS)[1:]]
            lines.append(f"| {mesh} | {size} | {shading} | {1000 * base:.1f} | "
                         + " | ".join(cells) + " |")
    return "\n".join(lines)


def child(spec: dict[str, object]) -> None:
    """Run one measurement in this fresh process and print its JSON."""
    name, mesh, size, views = (spec["renderer"], str(spec["mesh"]), int(spec["size"]),  # type: ignore[call-overload]
                               int(spec["views"]))  # type: ignore[call-overload]
    start_at = float(spec.get("start_at", 0.0))  # type: ignore[arg-type]
    if name == "worker":
        from pyshade.render import Renderer

        scene, cameras = scene_and_cameras(mesh, size, views)
        renderer = Renderer("egl")
        list(renderer.iter_views(scene, cameras[:WARMUP], outputs=("color", "depth")))
        time.sleep(max(start_at - time.time(), 0.0))
        began = time.time()
        for _ in renderer.iter_views(scene, cameras, outputs=("color", "depth")):
            pass
        print(json.dumps({"began": began, "ended": time.time()}))
        return
    if name == "floor":
        rates = time_floor(mesh, size, views)
    elif name == "pyrender":
        rates = time_pyrender(mesh, size, views)
    else:
        shading = str(name).split()[1]
        rates = time_pyshade(shading, mesh, size, views)
        if mesh == "8k":  # the variants on the small mesh only (time)
            plain = time_pyshade(shading, mesh, size, views, pipelined=False)
            rates.update({f"{k} (not pipelined)": v for k, v in plain.items()})
            tiles = time_pyshade(shading, mesh, size, views, atlas=ATLAS)
            rates.update({f"{k} (atlas)": v for k, v in tiles.items()})
    print(json.dumps(rates))


def spawn(spec: dict[str, object]) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, __file__, "--child", json.dumps(spec)],
                            stdout=subprocess.PIPE, text=True, cwd=ROOT)


def collect(process: subprocess.Popen[str]) -> dict[str, float]:
    out, _ = process.communicate()
    if process.returncode:
        raise SystemExit(f"a benchmark child failed (exit {process.returncode})")
    result: dict[str, float] = json.loads(out.strip().splitlines()[-1])
    return result


def workers(count: int, views: int) -> float:
    """Views/s of ``count`` processes rendering ``views`` views between them."""
    start_at = time.time() + 6.0  # after every worker's set-up
    processes = [spawn({"renderer": "worker", "mesh": "8k", "size": 128,
                        "views": views // count, "start_at": start_at}) for _ in range(count)]
    spans = [collect(p) for p in processes]
    wall = max(s["ended"] for s in spans) - min(s["began"] for s in spans)
    return (views // count) * count / wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--views", type=int, default=60, help="views per measurement")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--renderers", default=",".join(RENDERERS))
    parser.add_argument("--meshes", default=",".join(MESHES))
    parser.add_argument("--sizes", default=",".join(str(s) for s in SIZES))
    parser.add_argument("--markdown", type=Path)
    parser.add_argument("--profile", type=int, metavar="VIEWS",
                        help="profile VIEWS colour + depth views instead (8k, 128 x 128)")
    parser.add_argument("--ratios", action="store_true",
                        help="instead: each output set's time over colour's, in one process")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(json.loads(args.child))
        return
    if args.ratios:
        print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); {args.views} views, median of "
              f"{args.rounds} alternating rounds, one process\n")
        print(output_ratios(args.views, args.rounds))
        return
    if args.profile:
        print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL)\n")
        print(profile(args.profile))
        return
    renderers = args.renderers.split(",")
    cases = [(m, int(s)) for m in args.meshes.split(",") for s in args.sizes.split(",")]
    results: dict[tuple[str, int, str], list[dict[str, float]]] = {}
    for round_index in range(args.rounds):
        order = renderers if round_index % 2 == 0 else renderers[::-1]
        for mesh, size in cases:
            for name in order:
                # 100k triangles and 512 x 512 are slow for pyrender: fewer views there.
                views = args.views if (mesh, size) == ("8k", 128) else max(args.views // 3, 10)
                rates = collect(spawn({"renderer": name, "mesh": mesh, "size": size,
                                       "views": views}))
                results.setdefault((mesh, size, name), []).append(rates)
                print(f"round {round_index + 1}: {name}, {mesh}, {size}: "
                      + ", ".join(f"{k} {v:.0f}" for k, v in rates.items()), file=sys.stderr)
    one = [workers(1, 4 * args.views) for _ in range(args.rounds)]
    two = [workers(2, 4 * args.views) for _ in range(args.rounds)]

    def median(mesh: str, size: int, name: str, label: str) -> float | None:
        runs = results.get((mesh, size, name))
        if not runs or label not in runs[0]:
            return None
        return statistics.median(r[label] for r in runs)

    lines = [f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); {args.views} views per "
             f"measurement at 128 x 128 on the 8k sphere, a third of that elsewhere; "
             f"medians of {args.rounds} rounds, each renderer in a fresh process.", "",
             "| mesh | size | outputs | " + " | ".join(f"{r} views/s" for r in renderers)
             + " | gouraud / pyrender | phong / pyrender | phong time / floor time | "
             "gouraud not pipelined | phong not pipelined | gouraud atlas | phong atlas |",
             "|---" * (len(renderers) + 10) + "|"]
    for mesh, size in cases:
        for label in OUTPUT_SETS:
            cells = [median(mesh, size, r, label) for r in renderers]
            by = dict(zip(renderers, cells, strict=True))

            def ratio(a: float | None, b: float | None) -> str:
                return f"{a / b:.1f}x" if a and b else "-"

            unpiped = [median(mesh, size, f"pyshade {s}", f"{label} ({variant})")
                       for variant in ("not pipelined", "atlas") for s in ("gouraud", "phong")]
            lines.append(f"| {mesh} | {size} | {label} | "
                         + " | ".join(f"{c:.0f}" if c else "-" for c in cells)
                         + f" | {ratio(by.get('pyshade gouraud'), by.get('pyrender'))}"
                         f" | {ratio(by.get('pyshade phong'), by.get('pyrender'))}"
                         f" | {ratio(by.get('floor'), by.get('pyshade phong'))}"
                         + "".join(f" | {u:.0f}" if u else " | -" for u in unpiped) + " |")
    lines += ["", f"Workers (pyshade gouraud, 8k sphere, colour + depth, 128 x 128, "
              f"{4 * args.views} views): 1 process {statistics.median(one):.0f} views/s, "
              f"2 processes {statistics.median(two):.0f} views/s "
              f"({statistics.median(two) / statistics.median(one):.2f}x)."]
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        args.markdown.write_text(text + "\n")


if __name__ == "__main__":
    main()
