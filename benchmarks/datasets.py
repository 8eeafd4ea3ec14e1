"""Dataset rendering speed: views per second of an orbit, pyshade against its floor and pyrender.

    .venv/bin/pip install -e '.[dev,peers]'      # pyrender (optional extra)
    .venv/bin/python benchmarks/datasets.py [--views 100] [--rounds 5] [--markdown F]
    /work/shared/tools/quiet .venv/bin/python benchmarks/datasets.py ...  # on a quiet machine
    .venv/bin/python benchmarks/datasets.py --profile 300 [--loop render]  # a view's split
    .venv/bin/python benchmarks/datasets.py --ratios --views 40 --rounds 5   # planes' cost
    .venv/bin/python benchmarks/view_split.py [--no-gl]  # a view's split without cProfile

A UV sphere of 3,968 or 81,408 triangles ("4k", "80k"), one directional light, seen by an
orbit of cameras at 128 x 128 and 512 x 512; each view's outputs read back into NumPy
arrays: colour; colour + metric depth; colour + depth + object mask + normal. Renderers:

- floor gouraud / phong (benchmarks/floor.py): a bare moderngl loop written for this, the
  same mesh, cameras, attachments and readback, the lighting written bare (ambient +
  Lambert + Blinn-Phong, per vertex or per fragment, no guards), back faces culled as
  pyshade culls a closed mesh's hidden ones, matrices computed before the clock starts:
  what the draw and the readback cost with nothing else;
- pyshade gouraud / phong: ``Renderer.iter_views`` (which ``render_views`` wraps) as
  it runs by default (on llvmpipe each view drawn and read in turn; double-buffered
  targets, view k - 1 read while view k is drawn, where the driver overlaps them); with
  ``--variants`` also forced ``pipelined=True`` and ``atlas=16``;
- pyshade gouraud / phong render(): ``renderer.render(scene.seen_by(camera))`` per view,
  the loop users coming from pyrender write;
- pyrender: ``OffscreenRenderer.render`` per view (it always returns colour and depth;
  its mask is a second, segmentation pass; it has no normal output).

Every (renderer, mesh, size) runs in its own fresh process, the renderers alternating
(the order reversed every other round); cells are medians with the lowest and highest
round, ratios are of medians, the load average is printed before and after each round.
A second table gives each loop's main-thread CPU time a view (``time.thread_time``:
pyshade's own Python plus the part of the draw call llvmpipe runs in the calling thread,
not the waits for its rasteriser threads), which other jobs on the machine move far less
than views/s: pyshade's own cost is its excess over the floor's.
``--workers``: 1 and 2 processes rendering the 4k sphere's colour + depth at 128 x 128 at
the same time (each its share of the views), views/s over the wall time from a common
start.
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
MESHES = {"4k": (64, 32), "80k": (256, 160)}  # sphere segments: 3,968 and 81,408 triangles
SIZES = (128, 512)
RENDERERS = ("floor gouraud", "pyshade gouraud", "pyshade gouraud render()", "floor phong",
             "pyshade phong", "pyshade phong render()", "pyrender")
WARMUP = 3
ATLAS = 16  # views per atlas (4 x 4 tiles) in the atlas variant
# The main thread's CPU time a view (time.thread_time): the renderer's own Python and the
# part of the draw call llvmpipe runs in the calling thread, not the waits for its
# rasteriser threads. Other jobs on the machine move it far less than wall time.
CPU = "main-thread CPU ms"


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
def time_pyshade(shading: str, mesh: str, size: int, views: int,
                 pipelined: bool | None = None,
                 atlas: int = 0, loop: str = "iter_views") -> dict[str, float]:
    """Views/s of each output set: ``loop="iter_views"`` (``Renderer.iter_views``, which
    ``render_views`` wraps) or ``"render"`` (``render(scene.seen_by(camera))`` per view,
    as users coming from pyrender write it)."""
    from pyshade.render import Renderer

    scene, cameras = scene_and_cameras(mesh, size, views)
    scene = replace(scene, objects=tuple(replace(o, shading=shading)  # type: ignore[attr-defined]
                                         for o in scene.objects))  # type: ignore[attr-defined]
    renderer = Renderer("egl")
    rates = {}
    for label, outputs in OUTPUT_SETS.items():
        list(renderer.iter_views(scene, cameras[:WARMUP], outputs=outputs))  # compile, allocate
        started, cpu = time.perf_counter(), time.thread_time()
        if loop == "render":
            for camera in cameras:
                renderer.render(scene.seen_by(camera), outputs=outputs)  # type: ignore[attr-defined]
        else:
            for frame in renderer.iter_views(scene, cameras, outputs=outputs,
                                             pipelined=pipelined, atlas=atlas):
                frame.outputs["color"].shape  # noqa: B018 - each frame is complete here
        rates[label] = views / (time.perf_counter() - started)
        rates[f"{label} {CPU}"] = 1000 * (time.thread_time() - cpu) / views
    return rates


def time_floor(shading: str, mesh: str, size: int, views: int) -> dict[str, float]:
    """The bare moderngl loop of benchmarks/floor.py: the view-projection matrices are
    computed before the clock starts (the floor is the draw and the readback alone)."""
    from floor import Floor

    from pyshade.gpu.context import get_context

    scene, cameras = scene_and_cameras(mesh, size, views)
    sphere = scene.objects[0].mesh  # type: ignore[attr-defined]
    material = scene.objects[0].material  # type: ignore[attr-defined]
    light = scene.lights[0]  # type: ignore[attr-defined]
    to_light = np.asarray(light.direction, np.float64)  # toward the light
    terms = {"u_light_to": tuple(to_light / np.linalg.norm(to_light)),
             "u_ambient": tuple(np.multiply(material.rho_a, np.add(
                 scene.global_ambient, light.ambient))),  # type: ignore[attr-defined]
             "u_diffuse": tuple(np.multiply(light.diffuse, material.diffuse)),
             "u_specular": tuple(np.multiply(light.specular, material.specular)),
             "u_shininess": float(material.shininess)}
    ctx, _ = get_context("egl")
    ctx.__enter__()
    per_view = [(np.ascontiguousarray((c.projection_matrix() @ c.view_matrix()).T,  # type: ignore[attr-defined]
                                      np.float32).tobytes(),
                 tuple(float(v) for v in c.eye),  # type: ignore[attr-defined]
                 tuple(float(v) for v in c.forward()))  # type: ignore[attr-defined]
                for c in cameras]
    rates = {}
    for label, outputs in OUTPUT_SETS.items():
        floor = Floor(ctx, sphere.positions, sphere.normals, sphere.faces, size, shading,
                      outputs[1:], terms)
        for view in per_view[:WARMUP]:
            floor.view(*view)
        started, cpu = time.perf_counter(), time.thread_time()
        for view in per_view:
            floor.view(*view)
        rates[label] = views / (time.perf_counter() - started)
        rates[f"{label} {CPU}"] = 1000 * (time.thread_time() - cpu) / views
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
        started, cpu = time.perf_counter(), time.thread_time()
        run(label, views)
        rates[label] = views / (time.perf_counter() - started)
        rates[f"{label} {CPU}"] = 1000 * (time.thread_time() - cpu) / views
    offscreen.delete()
    return rates


# The per-view split: (label, what cProfile's cumulative time of these functions counts;
# "|" joins functions of one file that do not call each other, so none is counted twice).
SPLIT = (
    ("rules (validate, validate_view, Renderer.check)",
     ("validate.py:", "(validate)|(validate_view)")),
    ("planning (plan_frame)", ("plan.py:", "(plan_frame)")),
    ("matrices (camera_matrices)", ("matrices.py:", "(camera_matrices)")),
    ("recording (RecordedPass.seen_by, less matrices)", ("surfaces.py:", "(seen_by)")),
    ("playing (RecordedPass.play less the draw call)", ("surfaces.py:", "(play)")),
    ("draw call (vertex stage, binning)", ("~", "'render' of 'mgl.VertexArray'")),
    ("readback wait (glReadPixels)", ("~", "'read_into' of 'mgl.Framebuffer'")),
)


def profile(views: int, shading: str = "gouraud", loop: str = "iter_views") -> str:
    """cProfile of ``views`` colour + depth views (4k sphere, 128 x 128) through
    ``iter_views`` or ``render`` in a loop: the per-view split (rules, planning,
    matrices, recording, playing, draw call, readback wait, the rest) and the Python functions
    that take the most own time. The profiler slows Python (not the GL calls) down, so
    the Python shares read high."""
    import cProfile
    import pstats

    from pyshade.render import Renderer

    scene, cameras = scene_and_cameras("4k", 128, views)
    scene = replace(scene, objects=tuple(replace(o, shading=shading)  # type: ignore[attr-defined]
                                         for o in scene.objects))  # type: ignore[attr-defined]
    renderer = Renderer("egl")
    list(renderer.iter_views(scene, cameras[:WARMUP], outputs=("color", "depth")))
    profiler = cProfile.Profile()
    started = time.perf_counter()
    profiler.enable()
    if loop == "render":
        for camera in cameras:
            renderer.render(scene.seen_by(camera), outputs=("color", "depth"))  # type: ignore[attr-defined]
    else:
        for _ in renderer.iter_views(scene, cameras, outputs=("color", "depth")):
            pass
    profiler.disable()
    wall = time.perf_counter() - started
    stats = pstats.Stats(profiler).stats  # type: ignore[attr-defined]

    def cumulative(where: str, name: str) -> float:
        if where == "~":  # a C function: cProfile names it "<method 'x' of 'y' objects>"
            return sum(cum for (file, _, function), (_, _, _, cum, _) in stats.items()
                       if file == "~" and name in function)
        return sum(cum for (file, _, function), (_, _, _, cum, _) in stats.items()
                   if Path(file).name + ":" == where and f"({function})" in name.split("|"))

    split = {label: cumulative(*key) for label, key in SPLIT}
    split["recording (RecordedPass.seen_by, less matrices)"] -= split[
        "matrices (camera_matrices)"]
    split["playing (RecordedPass.play less the draw call)"] -= split[
        "draw call (vertex stage, binning)"]
    lines = [f"{views} views ({loop}, {shading}) in {wall:.2f} s with the profiler on "
             f"({views / wall:.0f} views/s; {1000 * wall / views:.2f} ms a view):", "",
             "| where | ms a view | share |", "|---|---|---|"]
    for label, seconds in (*split.items(), ("everything else", wall - sum(split.values()))):
        lines.append(f"| {label} | {1000 * seconds / views:.3f} | "
                     f"{100 * seconds / wall:.0f} % |")
    own = {f"{Path(file).name}:{line}({name})" if file != "~" else name: tottime
           for (file, line, name), (_, _, tottime, _, _) in stats.items()}
    lines += ["", "The largest own times:", ""]
    ranked = sorted(((v, k) for k, v in own.items()), reverse=True)
    lines += [f"- {k}: {1000 * v / views:.3f} ms a view" for v, k in ranked[:12]]
    return "\n".join(lines)


def output_ratios(views: int, rounds: int) -> str:
    """Each output set's time a view over colour alone's, in one process with the sets
    alternating (so load drifts hit all alike): the cost of the extra planes alone."""
    from pyshade.render import Renderer

    renderer = Renderer("egl")
    lines = ["| mesh | size | shading | colour ms | colour + depth | "
             "colour + depth + mask + normal |", "|---|---|---|---|---|---|"]
    for mesh, size in (("4k", 128), ("4k", 512)):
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
    name, mesh, size, views = (str(spec["renderer"]), str(spec["mesh"]), int(spec["size"]),  # type: ignore[call-overload]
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
    if name == "pyrender":
        rates = time_pyrender(mesh, size, views)
    elif name.startswith("floor "):
        rates = time_floor(name.split()[1], mesh, size, views)
    else:
        shading = name.split()[1]
        loop = "render" if name.endswith("render()") else "iter_views"
        rates = time_pyshade(shading, mesh, size, views, loop=loop)
        if spec.get("variants") and loop == "iter_views":
            double = time_pyshade(shading, mesh, size, views, pipelined=True)
            rates.update({f"{k} (pipelined)": v for k, v in double.items()})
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
    processes = [spawn({"renderer": "worker", "mesh": "4k", "size": 128,
                        "views": views // count, "start_at": start_at}) for _ in range(count)]
    spans = [collect(p) for p in processes]
    wall = max(s["ended"] for s in spans) - min(s["began"] for s in spans)
    return (views // count) * count / wall


def load_average() -> str:
    try:
        return ", ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "unknown"


def cell(runs: list[float]) -> str:
    """The median and the spread (lowest-highest) over rounds."""
    if not runs:
        return "-"
    return f"{statistics.median(runs):.0f} ({min(runs):.0f}-{max(runs):.0f})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--views", type=int, default=100, help="views per measurement")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--renderers", default=",".join(RENDERERS))
    parser.add_argument("--meshes", default=",".join(MESHES))
    parser.add_argument("--sizes", default=",".join(str(s) for s in SIZES))
    parser.add_argument("--markdown", type=Path)
    parser.add_argument("--variants", action="store_true",
                        help="also iter_views pipelined (double-buffered) and as a 16-view atlas")
    parser.add_argument("--workers", action="store_true",
                        help="also 1 and 2 processes rendering at the same time")
    parser.add_argument("--profile", type=int, metavar="VIEWS",
                        help="profile VIEWS colour + depth views instead (4k, 128 x 128)")
    parser.add_argument("--loop", choices=("iter_views", "render"), default="iter_views",
                        help="with --profile: the loop profiled")
    parser.add_argument("--ratios", action="store_true",
                        help="instead: each output set's time over colour's, in one process")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        child(json.loads(args.child))
        return
    if args.ratios:
        print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average {load_average()}; "
              f"{args.views} views, median of {args.rounds} alternating rounds, one process\n")
        print(output_ratios(args.views, args.rounds))
        return
    if args.profile:
        print(f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average {load_average()}\n")
        print(profile(args.profile, loop=args.loop))
        return
    renderers = args.renderers.split(",")
    cases = [(m, int(s)) for m in args.meshes.split(",") for s in args.sizes.split(",")]
    results: dict[tuple[str, int, str], list[dict[str, float]]] = {}
    loads = [load_average()]
    for round_index in range(args.rounds):
        order = renderers if round_index % 2 == 0 else renderers[::-1]
        for mesh, size in cases:
            for name in order:
                # The large mesh and 512 x 512 are slow for pyrender: fewer views there.
                views = args.views if (mesh, size) == ("4k", 128) else max(args.views // 3, 10)
                rates = collect(spawn({"renderer": name, "mesh": mesh, "size": size,
                                       "views": views, "variants": args.variants}))
                results.setdefault((mesh, size, name), []).append(rates)
                print(f"round {round_index + 1}: {name}, {mesh}, {size}: "
                      + ", ".join(f"{k} {v:.0f}" for k, v in rates.items()), file=sys.stderr)
        loads.append(load_average())

    def runs(mesh: str, size: int, name: str, label: str) -> list[float]:
        return [r[label] for r in results.get((mesh, size, name), []) if label in r]

    def median(mesh: str, size: int, name: str, label: str) -> float | None:
        values = runs(mesh, size, name, label)
        return statistics.median(values) if values else None

    def ratio(a: float | None, b: float | None) -> str:
        return f"{a / b:.2f}x" if a and b else "-"

    pyshade = [r for r in renderers if r.startswith("pyshade")]
    lines = [f"CPU: {cpu_name()}; GL: Mesa llvmpipe (EGL); load average before and after "
             f"each round: {' / '.join(loads)}. {args.views} views per measurement at "
             f"128 x 128 on the 4k sphere, a third of that elsewhere; views/s as median "
             f"(lowest-highest) of {args.rounds} rounds, each renderer in a fresh process, "
             "the renderers alternating; ratios of medians, each pyshade loop to the floor "
             "of its shading and to pyrender.", "",
             "| mesh | size | outputs | " + " | ".join(renderers)
             + "".join(f" | {r.removeprefix('pyshade ')} / floor" for r in pyshade)
             + " | best pyshade / pyrender |",
             "|---" * (3 + len(renderers) + len(pyshade) + 1) + "|"]
    for mesh, size in cases:
        for label in OUTPUT_SETS:
            ratios = [ratio(median(mesh, size, r, label),
                            median(mesh, size, f"floor {r.split()[1]}", label))
                      for r in pyshade]
            best = max((median(mesh, size, r, label) or 0.0 for r in pyshade), default=0.0)
            lines.append(f"| {mesh} | {size} | {label} | "
                         + " | ".join(cell(runs(mesh, size, r, label)) for r in renderers)
                         + "".join(f" | {c}" for c in ratios)
                         + f" | {ratio(best, median(mesh, size, 'pyrender', label))} |")
    lines += ["", "Main-thread CPU ms a view (medians of time.thread_time, in which waits "
              "do not count; in brackets pyshade less the floor of its shading):", "",
              "| mesh | size | outputs | " + " | ".join(renderers) + " |",
              "|---" * (3 + len(renderers)) + "|"]
    for mesh, size in cases:
        for label in OUTPUT_SETS:
            cpu_cells = []
            for r in renderers:
                mine = median(mesh, size, r, f"{label} {CPU}")
                floor = median(mesh, size, f"floor {r.split()[1]}", f"{label} {CPU}") \
                    if r.startswith("pyshade") else None
                cpu_cells.append("-" if mine is None else f"{mine:.2f}" + (
                    f" (+{mine - floor:.2f})" if floor is not None else ""))
            lines.append(f"| {mesh} | {size} | {label} | " + " | ".join(cpu_cells) + " |")
    lines += ["", "Time of colour + depth + mask + normal over colour alone (medians):", ""]
    for mesh, size in cases:
        spans = []
        for r in pyshade:
            colour = median(mesh, size, r, "colour")
            every = median(mesh, size, r, "colour + depth + mask + normal")
            spans.append(f"{r.removeprefix('pyshade ')} {ratio(colour, every)}")
        lines.append(f"- {mesh}, {size}: " + ", ".join(spans))
    if args.variants:
        lines += ["", "iter_views variants, colour + depth (medians):", ""]
        for mesh, size in cases:
            for r in pyshade:
                cells = [f"{variant} "
                         f"{median(mesh, size, r, f'colour + depth ({variant})') or 0:.0f}"
                         for variant in ("pipelined", "atlas")]
                if not r.endswith("render()"):
                    lines.append(f"- {mesh}, {size}, {r}: " + ", ".join(cells))
    if args.workers:
        one = [workers(1, 4 * args.views) for _ in range(args.rounds)]
        two = [workers(2, 4 * args.views) for _ in range(args.rounds)]
        lines += ["", f"Workers (pyshade gouraud, 4k sphere, colour + depth, 128 x 128, "
                  f"{4 * args.views} views): 1 process {statistics.median(one):.0f} views/s, "
                  f"2 processes {statistics.median(two):.0f} views/s "
                  f"({statistics.median(two) / statistics.median(one):.2f}x)."]
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        args.markdown.write_text(text + "\n")


if __name__ == "__main__":
    main()
