#version 450
bool glint_isnan(float x) { return (floatBitsToUint(x) & 0x7FFFFFFFu) > 0x7F800000u; }
bvec2 glint_isnan(vec2 x) { return greaterThan(floatBitsToUint(x) & uvec2(0x7FFFFFFFu), uvec2(0x7F800000u)); }
bvec3 glint_isnan(vec3 x) { return greaterThan(floatBitsToUint(x) & uvec3(0x7FFFFFFFu), uvec3(0x7F800000u)); }
bvec4 glint_isnan(vec4 x) { return greaterThan(floatBitsToUint(x) & uvec4(0x7FFFFFFFu), uvec4(0x7F800000u)); }
bool glint_isinf(float x) { return (floatBitsToUint(x) & 0x7FFFFFFFu) == 0x7F800000u; }
bvec2 glint_isinf(vec2 x) { return equal(floatBitsToUint(x) & uvec2(0x7FFFFFFFu), uvec2(0x7F800000u)); }
bvec3 glint_isinf(vec3 x) { return equal(floatBitsToUint(x) & uvec3(0x7FFFFFFFu), uvec3(0x7F800000u)); }
bvec4 glint_isinf(vec4 x) { return equal(floatBitsToUint(x) & uvec4(0x7FFFFFFFu), uvec4(0x7F800000u)); }
layout(location = 0) in vec4 tint;
layout(location = 0) out vec4 color;
void main() {
    bvec3 bad = glint_isnan(tint.rgb);
    color = any(bad) || glint_isinf(tint.a) ? vec4(0.0) : tint;
}
