#version 450
// The texture the compute stage wrote, sampled through a separate texture and sampler (the
// sampler in a descriptor set of its own).
layout(binding = 0) uniform texture2D ramp;
layout(set = 1, binding = 0) uniform sampler nearest;

layout(location = 0) out vec4 color;

void main() {
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(sampler2D(ramp, nearest), 0));
    color = texture(sampler2D(ramp, nearest), uv);
}
