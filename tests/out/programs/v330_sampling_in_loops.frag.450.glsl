#version 450
layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 viewDir;
layout(location = 0) out vec4 color;
layout(set = 0, binding = 1) uniform texture2D depthMap;
layout(set = 0, binding = 2) uniform sampler depthMap_sampler;
layout(set = 0, binding = 3) uniform texture2D diffuseMap;
layout(set = 0, binding = 4) uniform sampler diffuseMap_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    vec3 eye;
    float heightScale;
};
int layers = 16;
void main() {
    float layerDepth = 1.0 / float(layers);
    float current = 0.0;
    vec2 delta = viewDir.xy / viewDir.z * heightScale / float(layers);
    vec2 coords = uv;
    float depth = texture(sampler2D(depthMap, depthMap_sampler), coords).r;
    while (current < depth) {
        coords -= delta;
        depth = texture(sampler2D(depthMap, depthMap_sampler), coords).r;
        current += layerDepth;
    }
    if (coords.x > 1.0 || coords.y > 1.0 || coords.x < 0.0 || coords.y < 0.0)
        discard;
    vec4 c = texture(sampler2D(diffuseMap, diffuseMap_sampler), coords);
    if (c.a > 0.5)
        c.rgb *= 1.0 + fwidth(coords.x);
    color = c;
}
