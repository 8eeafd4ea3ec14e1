// The shadow maps (pyshade.web.shadows): each shadow-casting light's depth pass as
// pyshade.render.draw.shadow draws it, into a DEPTH_COMPONENT24 texture read as a
// sampler2DShadow (compared with <=, texels unfiltered, clamped to the edge); a point
// light's six faces are tiles of one texture. Drawn once: the maps do not depend on the
// camera. Then bound on their units with the uniforms shadow/shadow_lookup.glsl reads.

// shadows: the payload's; items: the viewer's objects (per-face vertex buffers);
// compile(vertex, fragment) gives a program. Returns the maps with their textures.
function pyshadeDrawShadowMaps(gl, shadows, items, compile, floats) {
  const program = compile(shadows.program.vertex, shadows.program.fragment);
  const position = gl.getAttribLocation(program, "in_position");
  const vaos = items.map((item) => {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, item.vbo);
    gl.enableVertexAttribArray(position);
    gl.vertexAttribPointer(position, 3, gl.FLOAT, false, 18 * 4, 0);  // payload.LAYOUT
    return vao;
  });
  gl.useProgram(program);
  const model = gl.getUniformLocation(program, "u_model");
  const viewProjection = gl.getUniformLocation(program, "u_light_view_projection");
  const largest = gl.getParameter(gl.MAX_TEXTURE_SIZE);
  const maps = shadows.maps.map((spec) => {
    if (Math.max(spec.size[0], spec.size[1]) > largest) {
      throw new Error("pyshade: a " + spec.size.join(" x ") + " shadow map exceeds this " +
                      "browser's largest texture (" + largest + "); lower the light's " +
                      "shadow_map_size (a point light's map is 3 x 2 faces)");
    }
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, spec.size[0], spec.size[1]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    const framebuffer = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, texture, 0);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) {
      throw new Error("pyshade: a " + spec.size.join(" x ") + " shadow map's depth target " +
                      "is incomplete in this browser (lower the light's shadow_map_size)");
    }
    // Depth test <, and the slope-scaled bias against acne: depths pushed back by the slope.
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.depthMask(true);
    gl.enable(gl.POLYGON_OFFSET_FILL);
    gl.polygonOffset(spec.slope_bias, 1.0);
    gl.viewport(0, 0, spec.size[0], spec.size[1]);
    gl.clearDepth(1.0);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    for (const view of spec.views) {
      gl.viewport(view.corner[0], view.corner[1], spec.face_size, spec.face_size);
      gl.uniformMatrix4fv(viewProjection, false, floats(view.matrix));
      for (const i of spec.casters) {
        gl.uniformMatrix4fv(model, false, items[i].model);
        gl.bindVertexArray(vaos[i]);
        gl.drawArrays(gl.TRIANGLES, 0, items[i].obj.count);
      }
    }
    gl.disable(gl.POLYGON_OFFSET_FILL);
    return { spec, texture, lookup: floats(spec.lookup) };
  });
  gl.bindVertexArray(null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return maps;
}

// The maps on their units (u_shadow_map_k) and their matrices, ranges, biases and texel
// sizes, as pyshade.render.draw.objects.bind_shadow_maps sets them; lookups (or null:
// the maps' own) are the mirror pass's, through the reflection.
function pyshadeBindShadowMaps(gl, program, maps, lookups) {
  if (maps.length === 0) return;
  const at = (name) => gl.getUniformLocation(program, name);
  const matrices = new Float32Array(16 * maps.length);
  const ranges = new Float32Array(2 * maps.length);
  maps.forEach((map, k) => {
    gl.activeTexture(gl.TEXTURE0 + map.spec.unit);
    gl.bindTexture(gl.TEXTURE_2D, map.texture);
    const sampler = at("u_shadow_map_" + k);
    if (sampler) gl.uniform1i(sampler, map.spec.unit);
    matrices.set(lookups ? lookups[k] : map.lookup, 16 * k);
    ranges.set(map.spec.depth_range, 2 * k);
  });
  const set = (name, apply) => { const where = at(name); if (where) apply(where); };
  set("u_shadow_matrix", (where) => gl.uniformMatrix4fv(where, false, matrices));
  set("u_shadow_depth_range", (where) => gl.uniform2fv(where, ranges));
  set("u_shadow_bias", (where) => gl.uniform1fv(where, maps.map((map) => map.spec.bias)));
  set("u_shadow_texel", (where) => gl.uniform1fv(where, maps.map((map) => map.spec.texel)));
}
