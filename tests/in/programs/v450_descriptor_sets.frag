#version 450
layout(set = 0, binding = 0) uniform Frame { mat4 viewProjection; vec4 lightDirection; } frame;
layout(set = 1, binding = 0) uniform texture2D albedo;
layout(set = 1, binding = 1) uniform sampler albedoSampler;
layout(set = 1, binding = 2) uniform Material { vec4 tint; float roughness; } material;
layout(location = 0) in vec3 vNormal;
layout(location = 1) in vec2 vUv;
layout(location = 0) out vec4 color;
void main() {
    float light = max(dot(normalize(vNormal), -frame.lightDirection.xyz), 0.0);
    vec4 base = texture(sampler2D(albedo, albedoSampler), vUv) * material.tint;
    color = vec4(base.rgb * light * (1.0 - 0.5 * material.roughness), base.a);
}
