#version 450
vec4 glint_textureGather(texture2D t, sampler s, vec2 p) { return vec4(0.0); }
vec4 glint_textureGather(texture2D t, sampler s, vec2 p, int c) { return vec4(0.0); }
ivec4 glint_textureGather(itexture2D t, sampler s, vec2 p) { return ivec4(0); }
ivec4 glint_textureGather(itexture2D t, sampler s, vec2 p, int c) { return ivec4(0); }
uvec4 glint_textureGather(utexture2D t, sampler s, vec2 p) { return uvec4(0u); }
uvec4 glint_textureGather(utexture2D t, sampler s, vec2 p, int c) { return uvec4(0u); }
vec4 glint_textureGather(textureCube t, sampler s, vec3 p) { return vec4(0.0); }
vec4 glint_textureGather(textureCube t, sampler s, vec3 p, int c) { return vec4(0.0); }
vec4 glint_textureGather(texture2D t, samplerShadow s, vec2 p, float r) { return vec4(0.0); }
vec4 glint_textureGather(textureCube t, samplerShadow s, vec3 p, float r) { return vec4(0.0); }
layout(set = 0, binding = 1) uniform texture2D shadowMap;
layout(set = 0, binding = 2) uniform samplerShadow shadowMap_sampler;
layout(set = 0, binding = 3) uniform texture2D albedo;
layout(set = 0, binding = 4) uniform sampler albedo_sampler;
layout(set = 0, binding = 5) uniform textureCube environment;
layout(set = 0, binding = 6) uniform sampler environment_sampler;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 lightCoord;
layout(location = 0) out vec4 color;
void main() {
    vec3 p = lightCoord.xyz / lightCoord.w * 0.5 + 0.5;
    float lit = dot(glint_textureGather(shadowMap, shadowMap_sampler, p.xy, p.z), vec4(0.25));
    float coverage = dot(glint_textureGather(albedo, albedo_sampler, uv, 3), vec4(0.25));
    vec4 green = glint_textureGather(environment, environment_sampler, vec3(uv * 2.0 - 1.0, 1.0), 1);
    color = vec4(texture(sampler2D(albedo, albedo_sampler), uv).rgb * lit + green.xyz * 0.1, coverage);
}
