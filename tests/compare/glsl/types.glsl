/*
types.glsl: one-line functions over each kind of GLSL type, for tests/compare/test_glsl_types.py
(each test works out the expected answer itself).
*/

int int_mad(int a, int b) { return a * b + 3; }
uvec3 uint_shift(uvec3 u) { return u << 1u; }
bool either(bvec2 flags) { return any(flags); }
bvec2 negated(bvec2 flags) { return not(flags); }
ivec2 ivec_abs_sum(ivec4 v) { return ivec2(abs(v.x) + abs(v.y), abs(v.z) + abs(v.w)); }
float identity(float x) { return x; }
vec3 mat3_times(mat3 m, vec3 v) { return m * v; }
vec3 second_column(mat2x3 m) { return m[1]; }
mat3x2 transposed(mat2x3 m) { return transpose(m); }
mat4 mat4_identity(mat4 m) { return m; }

float sum8(float a[8]) {
    float total = 0.0;
    for (int i = 0; i < 8; ++i) total += a[i];
    return total;
}

vec3[2] swap_pair(vec3 p[2]) { return vec3[2](p[1], p[0]); }

float split(float x, out int whole, inout int count) {
    whole = int(floor(x));
    count += 1;
    return fract(x);
}

void minmax(vec2 a, out float low, out float high) {
    low = min(a.x, a.y);
    high = max(a.x, a.y);
}

struct Weighted { float weight; vec2 x; };
float weighted_sum(Weighted w) { return w.weight * (w.x.x + w.x.y); }
