#version 450
vec3 glint_splat3(float x) { return vec3(x); }
vec3 glint_splat3(vec2 v) { return v.xxx; }
vec3 glint_splat3(vec3 v) { return v.xxx; }
vec3 glint_splat3(vec4 v) { return v.xxx; }
ivec3 glint_splat3(int x) { return ivec3(x); }
ivec3 glint_splat3(ivec2 v) { return v.xxx; }
ivec3 glint_splat3(ivec3 v) { return v.xxx; }
ivec3 glint_splat3(ivec4 v) { return v.xxx; }
uvec3 glint_splat3(uint x) { return uvec3(x); }
uvec3 glint_splat3(uvec2 v) { return v.xxx; }
uvec3 glint_splat3(uvec3 v) { return v.xxx; }
uvec3 glint_splat3(uvec4 v) { return v.xxx; }
bvec3 glint_splat3(bool x) { return bvec3(x); }
bvec3 glint_splat3(bvec2 v) { return v.xxx; }
bvec3 glint_splat3(bvec3 v) { return v.xxx; }
bvec3 glint_splat3(bvec4 v) { return v.xxx; }
vec2 glint_splat2(float x) { return vec2(x); }
vec2 glint_splat2(vec2 v) { return v.xx; }
vec2 glint_splat2(vec3 v) { return v.xx; }
vec2 glint_splat2(vec4 v) { return v.xx; }
ivec2 glint_splat2(int x) { return ivec2(x); }
ivec2 glint_splat2(ivec2 v) { return v.xx; }
ivec2 glint_splat2(ivec3 v) { return v.xx; }
ivec2 glint_splat2(ivec4 v) { return v.xx; }
uvec2 glint_splat2(uint x) { return uvec2(x); }
uvec2 glint_splat2(uvec2 v) { return v.xx; }
uvec2 glint_splat2(uvec3 v) { return v.xx; }
uvec2 glint_splat2(uvec4 v) { return v.xx; }
bvec2 glint_splat2(bool x) { return bvec2(x); }
bvec2 glint_splat2(bvec2 v) { return v.xx; }
bvec2 glint_splat2(bvec3 v) { return v.xx; }
bvec2 glint_splat2(bvec4 v) { return v.xx; }
layout(location = 0) in vec4 spread;
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float ambient;
};
void main() {
    float a = spread.a;
    vec3 n = normalize(spread.xyz);
    vec3 diffuse =glint_splat3( max(dot(n, vec3(0.0, 0.0, 1.0)), ambient)) ;
    vec2 both =glint_splat2( (a + ambient)) ;
    vec3 firsts =glint_splat3( normalize(spread)) ;
    ivec2 i =glint_splat2( int(a * 4.0)) ;
    bvec3 b =glint_splat3( (a > 0.5)) ;
    color = vec4(spread.rgb *vec3( a) + diffuse + firsts, a) + vec4(both, vec2(i)) + vec4(b, 1.0);
}
