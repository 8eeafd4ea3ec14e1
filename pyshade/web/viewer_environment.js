// The environment cube map reflections look up (pyshade.web.environment): float32 RGBA
// faces as pyshade.gpu.textures uploads them, nearest or linear filtered (linear float
// filtering is WebGL2's OES_texture_float_linear), bound on their unit with the
// orientation that turns the lookup.

function pyshadeEnvironment(gl, spec, bytes) {
  if (spec.filter !== "nearest" && !gl.getExtension("OES_texture_float_linear")) {
    throw new Error("pyshade: the environment is filtered " + spec.filter + " and this " +
                    "browser cannot filter float textures (OES_texture_float_linear); " +
                    "set the environment's filter = \"nearest\"");
  }
  const texels = new Float32Array(bytes(spec.texels).buffer);
  const size = spec.size, face = size * size * 4;
  const cube = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, cube);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  for (let f = 0; f < 6; f++) {  // +x, -x, +y, -y, +z, -z, as GL numbers them
    gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA32F, size, size, 0, gl.RGBA,
                  gl.FLOAT, texels.subarray(f * face, (f + 1) * face));
  }
  const filter = spec.filter === "nearest" ? gl.NEAREST : gl.LINEAR;
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, filter);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, filter);
  for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) {
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, wrap, gl.CLAMP_TO_EDGE);
  }
  return { spec, cube, orientation: new Float32Array(bytes(spec.orientation).buffer) };
}

// The cube on its unit, u_environment and u_environment_orientation, for a program that
// reads them (a reflective object's Phong variant); orientation (or null: the map's
// own) is the mirror pass's, turned by the reflection.
function pyshadeBindEnvironment(gl, program, environment, orientation) {
  const sampler = gl.getUniformLocation(program, "u_environment");
  if (environment === null || !sampler) return;
  gl.activeTexture(gl.TEXTURE0 + environment.spec.unit);
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, environment.cube);
  gl.uniform1i(sampler, environment.spec.unit);
  const turn = gl.getUniformLocation(program, "u_environment_orientation");
  if (turn) gl.uniformMatrix3fv(turn, false, orientation || environment.orientation);
}
