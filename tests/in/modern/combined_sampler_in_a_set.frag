#version 450
// A combined sampler's set is kept: its texture and sampler halves go to that set.
layout(set = 1, binding = 0) uniform sampler2D albedo;
layout(set = 0, binding = 0) uniform Frame { vec4 tint; } frame;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
    color = texture(albedo, uv) * frame.tint;
}
