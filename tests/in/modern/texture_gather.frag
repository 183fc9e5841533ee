#version 450
// textureGather (GLSL 4.60, 8.9.4): the four texels a bilinear lookup would read, one
// component of each; of a 2D texture with the default component (0) and with one given, of a
// cube map, of an integer texture, through a function taking the sampler, and of a shadow map
// with a reference depth (WGSL's textureGatherCompare), as percentage-closer filtering does.
layout(set = 0, binding = 0) uniform sampler2D heights;
layout(set = 0, binding = 1) uniform sampler2DShadow shadowMap;
layout(set = 0, binding = 2) uniform samplerCube sky;
layout(set = 0, binding = 3) uniform usampler2D ids;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 shadowCoord;
layout(location = 0) out vec4 color;

const int GREEN = 1;

vec4 reds(sampler2D s, vec2 p) {
    return textureGather(s, p);
}

void main() {
    vec4 h = textureGather(heights, uv, GREEN) + reds(heights, uv);
    float lit = dot(textureGather(shadowMap, shadowCoord.xy, shadowCoord.z), vec4(0.25));
    vec4 s = textureGather(sky, vec3(uv, 1.0), 2);
    uvec4 id = textureGather(ids, uv, 0);
    color = h * lit + s + vec4(id);
}
