"""Making a renderer's GL context current for a block, re-entrantly.

moderngl's ``with ctx:`` makes the context current and, on leaving, restores the previous
one (none): nesting it would leave the outer block without a context. A host that created
the context (a window's) keeps it current itself, so nothing is switched for it.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import moderngl


class CurrentContext:
    """``with current():`` runs the block with ``ctx`` current; blocks nest."""

    def __init__(self, ctx: moderngl.Context, external: bool) -> None:
        self.ctx = ctx
        self.external = external  # the host keeps its own context current
        self.depth = 0

    @contextmanager
    def __call__(self) -> Iterator[None]:
        if self.depth or self.external:
            self.depth += 1
            try:
                yield
            finally:
                self.depth -= 1
            return
        with self.ctx:
            self.depth = 1
            try:
                yield
            finally:
                self.depth = 0
