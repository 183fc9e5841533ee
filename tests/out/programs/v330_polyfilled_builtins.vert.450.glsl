#version 450
mat2 glint_outerProduct(vec2 c, vec2 r) { return mat2(c * r[0], c * r[1]); }
mat3x2 glint_outerProduct(vec2 c, vec3 r) { return mat3x2(c * r[0], c * r[1], c * r[2]); }
mat4x2 glint_outerProduct(vec2 c, vec4 r) { return mat4x2(c * r[0], c * r[1], c * r[2], c * r[3]); }
mat2x3 glint_outerProduct(vec3 c, vec2 r) { return mat2x3(c * r[0], c * r[1]); }
mat3 glint_outerProduct(vec3 c, vec3 r) { return mat3(c * r[0], c * r[1], c * r[2]); }
mat4x3 glint_outerProduct(vec3 c, vec4 r) { return mat4x3(c * r[0], c * r[1], c * r[2], c * r[3]); }
mat2x4 glint_outerProduct(vec4 c, vec2 r) { return mat2x4(c * r[0], c * r[1]); }
mat3x4 glint_outerProduct(vec4 c, vec3 r) { return mat3x4(c * r[0], c * r[1], c * r[2]); }
mat4 glint_outerProduct(vec4 c, vec4 r) { return mat4(c * r[0], c * r[1], c * r[2], c * r[3]); }
mat2 glint_matrixCompMult(mat2 a, mat2 b) { return mat2(a[0] * b[0], a[1] * b[1]); }
mat3 glint_matrixCompMult(mat3 a, mat3 b) { return mat3(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
mat4 glint_matrixCompMult(mat4 a, mat4 b) { return mat4(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]); }
mat2x3 glint_matrixCompMult(mat2x3 a, mat2x3 b) { return mat2x3(a[0] * b[0], a[1] * b[1]); }
mat2x4 glint_matrixCompMult(mat2x4 a, mat2x4 b) { return mat2x4(a[0] * b[0], a[1] * b[1]); }
mat3x2 glint_matrixCompMult(mat3x2 a, mat3x2 b) { return mat3x2(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
mat3x4 glint_matrixCompMult(mat3x4 a, mat3x4 b) { return mat3x4(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
mat4x2 glint_matrixCompMult(mat4x2 a, mat4x2 b) { return mat4x2(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]); }
mat4x3 glint_matrixCompMult(mat4x3 a, mat4x3 b) { return mat4x3(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]); }
bool glint_isnan(float x) { return (floatBitsToUint(x) & 0x7FFFFFFFu) > 0x7F800000u; }
bvec2 glint_isnan(vec2 x) { return greaterThan(floatBitsToUint(x) & uvec2(0x7FFFFFFFu), uvec2(0x7F800000u)); }
bvec3 glint_isnan(vec3 x) { return greaterThan(floatBitsToUint(x) & uvec3(0x7FFFFFFFu), uvec3(0x7F800000u)); }
bvec4 glint_isnan(vec4 x) { return greaterThan(floatBitsToUint(x) & uvec4(0x7FFFFFFFu), uvec4(0x7F800000u)); }
bool glint_isinf(float x) { return (floatBitsToUint(x) & 0x7FFFFFFFu) == 0x7F800000u; }
bvec2 glint_isinf(vec2 x) { return equal(floatBitsToUint(x) & uvec2(0x7FFFFFFFu), uvec2(0x7F800000u)); }
bvec3 glint_isinf(vec3 x) { return equal(floatBitsToUint(x) & uvec3(0x7FFFFFFFu), uvec3(0x7F800000u)); }
bvec4 glint_isinf(vec4 x) { return equal(floatBitsToUint(x) & uvec4(0x7FFFFFFFu), uvec4(0x7F800000u)); }
layout(location = 0) in vec4 p;
layout(location = 1) in vec3 n;
layout(location = 0) out vec4 tint;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
};
void main() {
    mat3 nn = glint_outerProduct(n, n);
    mat4 scale = glint_matrixCompMult(mvp, mat4(2.0));
    mat2x3 side = glint_outerProduct(n, p.xy);
    tint = vec4(nn[0] + side[1], 1.0);
    if (any(glint_isnan(p)) || glint_isinf(p.w))
        tint = vec4(1.0, 0.0, 1.0, 1.0);
    gl_Position = scale * p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
