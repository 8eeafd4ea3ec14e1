"""The worst ULP error of each of pyshade's GLSL lighting functions against its float64
NumPy twin, over a fixed set of inputs, as the Markdown table docs/checking.md shows.

    .venv/bin/python scripts/lighting_ulp_table.py [--backend egl] [--stage fragment]

The inputs are seeded random rows plus the extremes: near-zero vectors (|a| = 1e-20 and
1e-6), exact zeros, grazing angles (cosines of 1e-4 .. 1e-7 between light and normal),
s = -v (no halfway vector), parallel vectors and exponents 0, 1, 8, 64 and 1000. An ULP is
float32's spacing at the twin's value (pyshade.testing.ulp_error); where the twin's value
is below 1e-30 that spacing is a subnormal's, so such rows are counted by their absolute
error only (the "max abs" column covers every row). The worst row's case is named; a
second column leaves out twin values below 0.01, where a few 1e-8 of absolute rounding in
the dot products are thousands of ULPs of a small result.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

import numpy as np

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.compare.precision import ulp_error
from pyshade.reference import lighting as ref

Array = np.ndarray
TINY = 1e-30  # below this the twin's value is ulp-counted against subnormals: abs only
# Values this large are where a ULP count speaks of the function, not of cancellation
# near zero (a cosine of 1e-7 computed from unit vectors is 1e-7 +- 6e-8 in any float32).
LARGE = 0.01


def inputs(n: int = 4000, seed: int = 26) -> tuple[dict[str, Array], list[str]]:
    """The fixed rows (s, m, v vectors and an exponent f: random, then the extremes) and
    each row's case name."""
    rng = np.random.default_rng(seed)
    s, m, v = (rng.normal(size=(n, 3)) for _ in range(3))
    f = rng.choice([0.0, 1.0, 8.0, 64.0, 1000.0], n)
    cases = ["random"] * n
    k = 0

    def put(case: str, count: int = 20, **rows: Array | list[float] | float) -> None:
        nonlocal k
        for name, value in rows.items():
            {"s": s, "m": m, "v": v, "f": f}[name][k:k + count] = value
        cases[k:k + count] = [case] * count
        k += count

    up = np.array([0.0, 1.0, 0.0])
    for length in (0.0, 1e-20, 1e-6):
        put(f"|s| = {length:g}", s=up * length, m=up)
        put(f"|m| = {length:g}", m=up * length, s=up)
    for cosine in (1e-4, 1e-5, 1e-6, 1e-7):
        put(f"grazing, cos {cosine:g}", s=[np.sqrt(1 - cosine ** 2), cosine, 0.0], m=up,
            v=[0.0, 1.0, 1.0])
    put("s = -v", v=-s[k:k + 20])
    put("m parallel to s", m=s[k:k + 20] * 3.0)
    for exponent in (0.0, 1.0, 1000.0):
        put(f"f = {exponent:g}", f=exponent)
    columns = {name: a.astype(np.float32) for name, a in (("s", s), ("m", m), ("v", v),
                                                          ("f", f))}
    return columns, cases


# (file, function, result type, argument names, twin)
FUNCTIONS: list[tuple[str, str, str, tuple[str, ...], Callable[..., Array]]] = [
    ("math/safe_normalize.glsl", "safe_normalize", "vec3", ("s",), ref.safe_normalize),
    ("math/safe_cosine.glsl", "safe_cosine", "float", ("s", "m"), ref.safe_cosine),
    ("math/reflection_vector.glsl", "reflection_vector", "vec3", ("s", "m"),
     ref.reflection_vector),
    ("lighting/lambert.glsl", "lambert", "float", ("s", "m"), ref.lambert),
    ("lighting/halfway.glsl", "halfway", "vec3", ("s", "v"), ref.halfway),
    ("lighting/phong.glsl", "phong", "float", ("s", "m", "v", "f"), ref.phong),
    ("lighting/blinn.glsl", "blinn", "float", ("s", "m", "v", "f"), ref.blinn),
    ("math/safe_pow.glsl", "safe_pow", "float", ("c", "f"), ref.safe_pow),
    ("lighting/schlick_fresnel.glsl", "schlick_fresnel", "vec3", ("s", "m", "v"),
     ref.schlick_fresnel),
]
GLSL_NAMES = {"safe_normalize": ("a",), "safe_cosine": ("a", "b"), "safe_pow": ("c", "f"),
              "schlick_fresnel": ("rho_s", "h", "v"), "reflection_vector": ("s", "m"),
              "halfway": ("s", "v")}


def measure(backend: str | None, stage: str) -> list[str]:
    rows, cases = inputs()
    columns = dict(rows)
    columns["c"] = np.abs(ref.safe_cosine(rows["s"].astype(np.float64), rows["m"])
                          ).astype(np.float32)  # safe_pow's base: cosines, grazing included
    columns["rho"] = np.clip(np.abs(rows["v"]), 0, 1).astype(np.float32)
    lines = [f"| function | rows | worst ULP | in the case | worst ULP where twin >= {LARGE:g}"
             " | max abs error |", "|---|---|---|---|---|---|"]
    for include, name, returns, names, twin in FUNCTIONS:
        given = [columns["rho"] if (name == "schlick_fresnel" and a == "s") else columns[a]
                 for a in names]
        glsl_names = GLSL_NAMES.get(name, names)
        types = ["float" if a in ("f", "c") else "vec3" for a in names]
        gpu = np.asarray(run_glsl_function(
            include, name, returns,
            {g: (t, x) for g, t, x in zip(glsl_names, types, given, strict=True)},
            backend=backend, stage=stage), np.float64)
        expected = np.asarray(twin(*[x.astype(np.float64) for x in given]), np.float64)
        ulps = np.where(np.abs(expected) < TINY, 0.0, ulp_error(gpu, expected))
        per_row = ulps.reshape(len(gpu), -1).max(axis=1)
        worst = int(np.argmax(per_row))
        large = np.where(np.abs(expected) >= LARGE, ulps, 0.0).max()
        absolute = float(np.abs(gpu - expected).max())
        lines.append(f"| `{name}` | {len(gpu)} | {per_row[worst]:.3g} | {cases[worst]} | "
                     f"{large:.3g} | {absolute:.2g} |")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--backend", default=None)
    parser.add_argument("--stage", default="fragment", choices=["fragment", "vertex", "compute"])
    args = parser.parse_args()
    print("\n".join(measure(args.backend, args.stage)))


if __name__ == "__main__":
    main()
