"""pyshade view's frame time against a headless render of the same frames.

    xvfb-run -s "-screen 0 1024x768x24" .venv/bin/python benchmarks/view_frames.py \\
        [SCENE ...] [--size 640x480] [--frames 30]

On the window's own context, per scene: the window's frame (the Renderer's draw into its
target, the copy into the window, GPU work finished), the Renderer's draw alone, and a
headless-style render of the same frame (draw + read back into NumPy). The camera orbits
a little every frame, as while dragging. Medians after two warm-up frames (the programs
compiled), and the window frame's ratio to the render within the same run.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from pyshade.scene import Scene
from pyshade.viewer import controls
from pyshade.viewer.window import Viewer

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = [ROOT / "scenes" / f"{name}.toml" for name in ("showcase", "textured", "shadows",
                                                          "mirror")]


def _median_ms(run: object, frames: int, viewer: Viewer) -> float:
    times = []
    for k in range(frames + 2):
        viewer.state = controls.orbit_by(viewer.state, viewer.scene, 3.0, 0.0)
        started = time.perf_counter()
        run()  # type: ignore[operator]
        viewer.ctx.finish()
        if k >= 2:
            times.append(1000.0 * (time.perf_counter() - started))
    return statistics.median(times)


def measure(scene: Path, size: tuple[int, int], frames: int) -> tuple[float, float, float]:
    """(window frame, draw alone, draw + read back) medians in ms."""
    viewer = Viewer(scene, size=size)
    try:
        def drawn() -> Scene:
            return controls.apply(viewer.scene, viewer.state)

        window = _median_ms(viewer.draw, frames, viewer)
        draw = _median_ms(lambda: viewer.renderer.draw(drawn(), size=size), frames, viewer)
        render = _median_ms(lambda: viewer.renderer.render(drawn(), size=size), frames, viewer)
    finally:
        viewer.close()
    return window, draw, render


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*", type=Path, default=DEFAULT)
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--frames", type=int, default=30)
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    print(f"{width}x{height}, median of {args.frames} frames, ms\n")
    print("| scene | window frame | draw alone | draw + read back | window / render |")
    print("|---|---|---|---|---|")
    for scene in args.scenes:
        window, draw, render = measure(scene, (width, height), args.frames)
        print(f"| {scene.stem} | {window:.1f} | {draw:.1f} | {render:.1f} | "
              f"{window / render:.2f} |", flush=True)


if __name__ == "__main__":
    main()
