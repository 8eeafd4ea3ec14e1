"""The GPU's pass drawers, one per pass kind of the frame plan: shadow maps
(:mod:`.shadow`), the mirror's reflection (:mod:`.mirror`), surface passes
(:mod:`.surfaces`, per object :mod:`.objects`, blended objects :mod:`.blend`); the
executor (:mod:`pyshade.render.executor`) runs them in the plan's order. Each drawer gets
a draw context, never the Renderer."""
