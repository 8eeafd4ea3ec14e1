"""The renderer's GPU resources, one concern a module.

Every long-lived GL object a :class:`~pyshade.render.Renderer` makes lives in one named
cache of its :class:`~pyshade.gpu.registry.Registry` (``Renderer.caches``), each with its
limit, eviction policy and statistics (``Renderer.cache_stats()``):

=================== ========== ===================================================
cache               policy     holds
=================== ========== ===================================================
programs            keep       one compiled program per ShaderFeatures (programs)
meshes              lru 32     vertex and index buffers, vertex arrays (meshes)
targets             lru 4      output-plan render targets, by PlanKey (targets)
lent_targets        keep       targets lent to a pipeline until given back (targets)
textures            lru 16     material images (textures)
environment_cubes   fifo 4     environment cube maps (textures)
blank_texture       keep       the 1 x 1 stand-in texture (textures)
uniform_blocks      keep       one buffer per uniform block (uniforms)
shadow_maps         keep       depth maps by light index and size (targets)
mirror_targets      fifo 2     the planar mirror pass's image (targets)
encode_passes       keep       the sRGB output pass and its per-size targets
glsl_eval_programs  fifo 64    pyshade.compare.glsl_eval's programs (made on first use)
=================== ========== ===================================================

- :mod:`.registry`: :class:`~.registry.Cache`, :class:`~.registry.Registry`;
- :mod:`.gl_state`: GL state set for a block and restored after it, also on errors;
- :mod:`.programs`, :mod:`.meshes`, :mod:`.textures`, :mod:`.uniforms`,
  :mod:`.targets`: each kind of object, how it is made and cached;
- :mod:`.units`: texture units and uniform-block bindings.
"""
