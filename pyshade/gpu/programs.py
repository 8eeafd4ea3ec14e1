"""Compiled shader programs, one per :class:`~pyshade.variant.source.ShaderFeatures` variant.

A variant is compiled on first use and kept (a scene needs a handful; the key is the
hashable feature set). Its uniform blocks are bound to pyshade's binding points and, in
the uber program, every sampler to its own texture unit once, at compile time.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import moderngl

from ..variant.report import set_uniform
from ..variant.source import ShaderFeatures, compile_program, variant_sources
from .registry import Cache, Registry
from .units import BINDINGS, sampler_units


def _release(program: moderngl.Program) -> None:
    program.release()


class Programs:
    """The registry's ``programs`` cache and how long each variant took to compile."""

    def __init__(self, ctx: moderngl.Context, caches: Registry,
                 shader_root: Path | None = None) -> None:
        self.ctx = ctx
        self.shader_root = shader_root
        self.cache: Cache[ShaderFeatures, moderngl.Program] = caches.add(
            Cache("programs", _release, policy="keep"))
        self.compile_seconds: dict[ShaderFeatures, float] = {}

    def get(self, features: ShaderFeatures) -> moderngl.Program:
        """The program for a variant, compiled on first use only (the context current)."""
        program = self.cache.use(features)
        if program is None:
            started = time.perf_counter()
            program = self.compile(features)
            self.compile_seconds[features] = time.perf_counter() - started
            self.cache.add(features, program)
        return program

    def compile(self, features: ShaderFeatures) -> moderngl.Program:
        """A fresh program for a variant (not cached)."""
        program = compile_program(self.ctx, variant_sources(features, self.shader_root))
        for name, binding in BINDINGS.items():
            block = program.get(name, None)
            if isinstance(block, moderngl.UniformBlock):
                block.binding = binding
        if features.uber:
            for name, unit in sampler_units().items():
                set_uniform(program, name, unit)
        return program

    def reload(self, replaced: Callable[[moderngl.Program], None]) -> int:
        """Recompile every held program from the GLSL files as they are now; all or
        nothing (a failure releases the new ones and raises, the old stay in use).
        ``replaced(old)`` runs before each old program is released."""
        variant_sources.cache_clear()  # its texts were read from the files before
        fresh: dict[ShaderFeatures, moderngl.Program] = {}
        try:
            for features in self.cache:
                fresh[features] = self.compile(features)
        except Exception:
            for program in fresh.values():
                program.release()
            raise
        for features, program in fresh.items():
            replaced(self.cache[features])
            self.cache.add(features, program)  # releases the old one
        return len(fresh)
