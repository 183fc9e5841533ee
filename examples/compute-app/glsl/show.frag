#version 450
// The texture the compute stage wrote, sampled through a separate texture and sampler.
layout(binding = 0) uniform texture2D ramp;
layout(binding = 1) uniform sampler nearest;

layout(location = 0) out vec4 color;

void main() {
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(sampler2D(ramp, nearest), 0));
    color = texture(sampler2D(ramp, nearest), uv);
}
