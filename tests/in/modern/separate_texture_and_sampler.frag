#version 450
// Vulkan's GLSL: a texture and a sampler declared apart and combined where sampled, at the
// sets and bindings written.
layout(set = 0, binding = 0) uniform texture2D albedo;
layout(set = 0, binding = 1) uniform sampler linearSampler;
layout(set = 0, binding = 2) uniform texture2D shadowMap;
layout(set = 0, binding = 3) uniform samplerShadow shadowSampler;
layout(set = 1, binding = 0) uniform Material { vec4 tint; } material;
layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 shadowCoord;
layout(location = 0) out vec4 color;
void main() {
    float lit = texture(sampler2DShadow(shadowMap, shadowSampler), shadowCoord);
    color = texture(sampler2D(albedo, linearSampler), uv) * material.tint * lit;
}
