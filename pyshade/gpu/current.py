"""Making a renderer's GL context current for a block, re-entrantly.

moderngl's ``with ctx:`` makes the context current and, on leaving, restores the previous
one (none): nesting it would leave the outer block without a context. A host that created
the context (a window's) keeps it current itself, so nothing is switched for it.
"""

from __future__ import annotations

from types import TracebackType

import moderngl


class CurrentContext:
    """``with current():`` runs the block with ``ctx`` current; blocks nest.

    A plain context manager rather than a generator one: a dataset enters it once per
    view, and contextlib's generator protocol costs several times the switch itself."""

    def __init__(self, ctx: moderngl.Context, external: bool) -> None:
        self.ctx = ctx
        self.external = external  # the host keeps its own context current
        self.depth = 0

    def __call__(self) -> CurrentContext:
        return self

    def __enter__(self) -> None:
        if self.depth == 0 and not self.external:
            self.ctx.__enter__()  # type: ignore[no-untyped-call]
        self.depth += 1

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        self.depth -= 1
        if self.depth == 0 and not self.external:
            self.ctx.__exit__(kind, error, trace)  # type: ignore[no-untyped-call]
