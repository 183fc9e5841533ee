#version 450
layout(location = 0) out vec4 fragColor;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec2 resolution;
};
void main() {
    vec2 uv = gl_FragCoord.xy / resolution;
    fragColor = gl_FrontFacing ? vec4(uv, 0.0, 1.0) : vec4(1.0);
}
