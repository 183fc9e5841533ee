#version 150
in vec3 dir;
uniform sampler2D albedo;
uniform samplerCube sky;
uniform sampler2DShadow shadowMap;
uniform sampler3D volume;
uniform isampler2D ids;
uniform usampler2D masks;
uniform vec3 shadowCoord;
out vec4 o;
void main() {
    vec4 a = texture(albedo, dir.xy);
    vec4 s = textureCube(sky, dir);
    float sh = texture(shadowMap, shadowCoord);
    vec4 legacy = shadow2D(shadowMap, shadowCoord);
    vec4 v = texture3D(volume, dir);
    ivec4 i = texelFetch(ids, ivec2(0, 0), 0);
    uvec4 m = texelFetch(masks, ivec2(1, 1), 0);
    ivec2 size = textureSize(albedo, 0);
    o = a + s * sh + legacy + v + vec4(i) + vec4(m) + vec4(size, 0.0, 0.0);
}
