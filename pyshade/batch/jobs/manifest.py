"""Job manifests, TOML or JSONL, read into :class:`~.job.Job` values: every key checked,
with one SceneError naming the file, the key path and what is allowed."""

from __future__ import annotations

import json
import os
import tomllib
from pathlib import Path
from typing import Any

from ...errors import SceneError, did_you_mean
from ...outputs.encoding import ENCODINGS
from ...render.renderer import OUTPUT_TYPES, OUTPUTS
from .job import Job

_KEYS = {"scene", "output", "outputs", "size", "dtype", "samples", "camera", "turntable",
         "turns", "name", "encoding"}


def load_manifest(path: str | Path) -> list[Job]:
    """Read a TOML or JSONL manifest into jobs (a turntable job becomes one per frame)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise _bad(path, "<file>", f"cannot be read: {exc.strerror or exc}") from None
    # Absolute, so jobs mean the same files in any worker's folder.
    base = Path(os.path.abspath(path)).parent
    defaults: dict[str, Any] = {}
    if path.suffix == ".jsonl":
        tables = _jsonl_tables(path, text)
    else:
        tables, defaults = _toml_tables(path, text)
    jobs = [job for key, table in tables for job in _job_fields(path, key, table, defaults, base)]
    if not jobs:
        raise _bad(path, "jobs", "the manifest has no jobs; add [[jobs]] tables")
    ids = [job.id for job in jobs]
    duplicate = next((i for i in ids if ids.count(i) > 1), None)
    if duplicate:
        raise _bad(path, duplicate, "two jobs have this name; give each job a unique name")
    return jobs


def _jsonl_tables(path: Path, text: str) -> list[tuple[str, dict[str, Any]]]:
    """(``line N``, job table) for each non-blank line of a JSONL manifest."""
    tables = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            tables.append((f"line {number}", json.loads(line)))
        except json.JSONDecodeError as exc:
            raise _bad(path, f"line {number}", f"is not valid JSON: {exc.msg}") from None
    return tables


def _toml_tables(path: Path, text: str
                 ) -> tuple[list[tuple[str, dict[str, Any]]], dict[str, Any]]:
    """(``jobs[i]``, job table) for each [[jobs]] table of a TOML manifest, and its
    [defaults]."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _bad(path, "<toml>", f"is not valid TOML: {exc}") from None
    unknown = set(data) - {"defaults", "jobs"}
    if unknown:
        name = sorted(unknown)[0]
        raise _bad(path, name, f"unknown key{did_you_mean(name, ('defaults', 'jobs'))}",
                   "defaults, jobs")
    defaults: dict[str, Any] = data.get("defaults", {})
    return [(f"jobs[{i}]", t) for i, t in enumerate(data.get("jobs", []))], defaults


def _bad(source: Path, key: str, problem: str, allowed: str | None = None) -> SceneError:
    return SceneError(str(source), key, problem, allowed)


def _job_fields(source: Path, key: str, table: dict[str, Any], defaults: dict[str, Any],
                base: Path) -> list[Job]:
    """The job(s) of one table over the defaults: one, or one per turntable frame; its
    paths relative to ``base`` (the manifest's folder)."""
    for name in table:
        if name not in _KEYS:
            raise _bad(source, f"{key}.{name}", f"unknown key{did_you_mean(name, _KEYS)}",
                       ", ".join(sorted(_KEYS)))
    merged = {**defaults, **table}
    for required in ("scene", "output"):
        if not isinstance(merged.get(required), str):
            raise _bad(source, f"{key}.{required}", "is missing or not a string")
    common = _settings(source, key, merged)
    frames = merged.get("turntable")
    if frames is not None and not (isinstance(frames, int) and frames > 0):
        raise _bad(source, f"{key}.turntable", f"must be a positive frame count, got {frames!r}")
    scene = Path(merged["scene"])
    stem = Path(merged["output"])
    common["scene"] = scene if scene.is_absolute() else base / scene
    common["turns"] = float(merged.get("turns", 1.0))
    stem = stem if stem.is_absolute() else base / stem
    name = merged.get("name", key)
    if frames is None:
        return [Job(id=str(name), stem=stem, **common)]
    return [Job(id=f"{name}#{i}", stem=stem / f"frame_{i:05d}", turntable=(i, frames),
                **common) for i in range(frames)]


def _settings(source: Path, key: str, merged: dict[str, Any]) -> dict[str, Any]:
    """The render settings of a job table as Job fields: outputs, size, dtype, samples,
    encoding and camera overrides, each checked."""
    outputs = merged.get("outputs", ["color"])
    if isinstance(outputs, str):
        outputs = [outputs]
    unknown = [o for o in outputs if o not in OUTPUTS]
    if unknown or not outputs:
        raise _bad(source, f"{key}.outputs", f"unknown output {unknown[0]!r}" if unknown
                   else "is empty", ", ".join(OUTPUTS))
    size = merged.get("size")
    if size is not None and not (isinstance(size, list) and len(size) == 2 and all(
            isinstance(v, int) and v > 0 for v in size)):
        raise _bad(source, f"{key}.size", f"must be [width, height] in pixels, got {size!r}")
    dtype = merged.get("dtype", "uint8")
    if dtype not in OUTPUT_TYPES:
        raise _bad(source, f"{key}.dtype", f"unknown value {dtype!r}", ", ".join(OUTPUT_TYPES))
    samples = merged.get("samples", 0)
    if samples not in (0, 2, 4, 8):
        raise _bad(source, f"{key}.samples", f"{samples!r}", "0, 2, 4, 8")
    encoding = merged.get("encoding")
    if encoding is not None and encoding not in ENCODINGS:
        raise _bad(source, f"{key}.encoding", f"unknown value {encoding!r}", ", ".join(ENCODINGS))
    camera = merged.get("camera", {})
    if not isinstance(camera, dict):
        raise _bad(source, f"{key}.camera", "must be a table of camera fields")
    return {"outputs": tuple(outputs), "size": tuple(size) if size else None, "dtype": dtype,
            "samples": samples,
            "camera": tuple(sorted((k, _frozen(v)) for k, v in camera.items())),
            "encoding": encoding}


def _frozen(value: Any) -> Any:
    return tuple(_frozen(v) for v in value) if isinstance(value, list) else value
