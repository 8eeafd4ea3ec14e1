"""The shader-variant step: a :class:`~.source.ShaderFeatures` value becomes GLSL source.

The switch table (:mod:`.switch_table`, its row kinds in :mod:`.switch_kinds`) turns
features into the defines of ``shaders/interface/features.glsl`` or the uber program's
uniforms; :mod:`.source` assembles a program's stages, resolving ``#include`` with a line
map so compile errors name the original file and line; :mod:`.report` holds the uber
program's run-time switches and the ``explain()`` report.
"""
