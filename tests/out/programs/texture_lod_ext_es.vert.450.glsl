#version 450
layout(location = 0) in vec2 p;
layout(location = 0) out vec2 uv;
layout(set = 0, binding = 0) uniform texture2D displacement;
layout(set = 0, binding = 1) uniform sampler displacement_sampler;
void main() {
    uv = p;
    gl_Position = vec4(p + textureLod(sampler2D(displacement, displacement_sampler), p, 0.0).xy, 0.0, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
