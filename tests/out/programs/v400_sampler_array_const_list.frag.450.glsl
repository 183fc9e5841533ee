#version 450
const int BASE = 1, LAYERS = BASE + 2;
layout(location = 0) in vec2 vUv;
layout(location = 1) in vec3 vWorld;
layout(set = 0, binding = 1) uniform texture2D uLayers__0;
layout(set = 0, binding = 2) uniform sampler uLayers__0_sampler;
layout(set = 0, binding = 3) uniform texture2D uLayers__1;
layout(set = 0, binding = 4) uniform sampler uLayers__1_sampler;
layout(set = 0, binding = 5) uniform texture2D uLayers__2;
layout(set = 0, binding = 6) uniform sampler uLayers__2_sampler;
layout(location = 0) out vec4 fragColor;
void main() {
    vec4 a = texture(sampler2D(uLayers__1, uLayers__1_sampler), vUv);
    vec4 b = texture(sampler2D(uLayers__2, uLayers__2_sampler), vUv * 2.0);
    fragColor = mix(a, b, clamp(vWorld.z, 0.0, 1.0));
}
