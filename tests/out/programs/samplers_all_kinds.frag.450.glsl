#version 450
layout(location = 0) in vec3 dir;
layout(set = 0, binding = 1) uniform texture2D albedo;
layout(set = 0, binding = 2) uniform sampler albedo_sampler;
layout(set = 0, binding = 3) uniform textureCube sky;
layout(set = 0, binding = 4) uniform sampler sky_sampler;
layout(set = 0, binding = 5) uniform texture2D shadowMap;
layout(set = 0, binding = 6) uniform samplerShadow shadowMap_sampler;
layout(set = 0, binding = 7) uniform texture3D volume;
layout(set = 0, binding = 8) uniform sampler volume_sampler;
layout(set = 0, binding = 9) uniform itexture2D ids;
layout(set = 0, binding = 10) uniform sampler ids_sampler;
layout(set = 0, binding = 11) uniform utexture2D masks;
layout(set = 0, binding = 12) uniform sampler masks_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec3 shadowCoord;
};
layout(location = 0) out vec4 o;
void main() {
    vec4 a = texture(sampler2D(albedo, albedo_sampler), dir.xy);
    vec4 s = texture(samplerCube(sky, sky_sampler), dir);
    float sh = texture(sampler2DShadow(shadowMap, shadowMap_sampler), shadowCoord);
    vec4 legacy = vec4(texture(sampler2DShadow(shadowMap, shadowMap_sampler), shadowCoord));
    vec4 v = texture(sampler3D(volume, volume_sampler), dir);
    ivec4 i = texelFetch(isampler2D(ids, ids_sampler), ivec2(0, 0), 0);
    uvec4 m = texelFetch(usampler2D(masks, masks_sampler), ivec2(1, 1), 0);
    ivec2 size = textureSize(sampler2D(albedo, albedo_sampler), 0);
    o = a + s * sh + legacy + v + vec4(i) + vec4(m) + vec4(size, 0.0, 0.0);
}
