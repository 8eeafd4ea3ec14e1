"""The renderer's GPU resources, one concern a module.

- :mod:`.registry`: named caches with limits, eviction policies and statistics;
- :mod:`.gl_state`: GL state set for a block and restored after it.
"""
