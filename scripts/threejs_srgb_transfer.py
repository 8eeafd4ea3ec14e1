"""three.js's sRGB output transfer against pyshade's encode: the 8-bit codes each GLSL
function gives for the same linear values, against the twin's
``pyshade.outputs.encoding.quantize(I, "srgb")`` (the figures in docs/web.md, section
"three.js"). Needs EGL or OSMesa (glsl_eval runs both functions on Mesa).

    python scripts/threejs_srgb_transfer.py [--samples 4194304] [--backend egl]

three's function is read from the vendored bundle (examples/web/vendor/three.bundle.min.js,
the ``colorspace_pars_fragment`` chunk), so the figures are the bundled three's own:

    sRGBTransferOETF(x) = 1.055 x^0.41666 - 0.055   (12.92 x where x <= 0.0031308)

pyshade's ``shaders/outputs/encode_srgb.glsl`` is IEC 61966-2-1's, with 1 / 2.4 for the
exponent. The inputs are ``--samples`` evenly spaced linear values in [0, 1], as float32.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

import numpy as np
import numpy.typing as npt

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pyshade.compare.glsl_eval import run_glsl_function  # noqa: E402
from pyshade.outputs.encoding import quantize  # noqa: E402

BUNDLE = ROOT / "examples" / "web" / "vendor" / "three.bundle.min.js"
# The chunk is a template literal in the bundle: the function's text up to its closing
# brace at the start of a line.
THREE_OETF = re.compile(r"vec4 sRGBTransferOETF\( in vec4 value \) \{\n.*?\n\}", re.S)


def three_oetf_source() -> str:
    """The bundled three's sRGBTransferOETF, as GLSL text."""
    found = THREE_OETF.search(BUNDLE.read_text())
    if found is None:
        sys.exit(f"no sRGBTransferOETF in {BUNDLE}: rebuild it with "
                 "examples/web/vendor/bundle-three.sh")
    return found.group(0)


def unorm8(values: npt.NDArray[np.floating]) -> npt.NDArray[np.int64]:
    """An 8-bit target's conversion of values in [0, 1]: round(v * 255)."""
    return np.round(np.clip(values.astype(np.float64), 0.0, 1.0) * 255).astype(np.int64)


def report(name: str, codes: npt.NDArray[np.int64], twin: npt.NDArray[np.int64]) -> None:
    differ = codes != twin
    print(f"| {name} | {int(differ.sum())} of {len(twin)} ({100 * differ.mean():.4f} %) | "
          f"{int(np.abs(codes - twin).max())} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1 << 22)
    parser.add_argument("--backend", default=None, help="egl or osmesa (default: the "
                        "suite's default backend)")
    args = parser.parse_args()
    linear = np.linspace(0.0, 1.0, args.samples, dtype=np.float32)
    twin = quantize(linear[:, None], "srgb").astype(np.int64)[:, 0]
    source = three_oetf_source()
    print(f"three: {source.splitlines()[1].strip()}")
    with tempfile.TemporaryDirectory() as folder:
        three_file = Path(folder) / "three_srgb_oetf.glsl"
        three_file.write_text(source + "\n")
        three = run_glsl_function(three_file, "sRGBTransferOETF", "vec4", {
            "value": ("vec4", np.repeat(linear[:, None], 4, axis=1))}, backend=args.backend)
    ours = run_glsl_function("outputs/encode_srgb.glsl", "encode_srgb", "vec3", {
        "linear": ("vec3", np.repeat(linear[:, None], 3, axis=1))}, backend=args.backend)
    print("| encode | 8-bit codes unlike the twin's | largest difference (1/255) |")
    print("|---|---|---|")
    report("pyshade encode_srgb.glsl", unorm8(np.asarray(ours)[:, 0]), twin)
    report("three sRGBTransferOETF", unorm8(np.asarray(three)[:, 0]), twin)
    # The formula alone, in float64: what three's exponent does without float32 rounding.
    x = linear.astype(np.float64)
    exact_three = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 0.41666) - 0.055)
    report("three's formula in float64", unorm8(exact_three), twin)


if __name__ == "__main__":
    main()
