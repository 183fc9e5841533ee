#version 450
// textureGather's component must be a constant (GLSL 4.60, 8.9.4).
layout(set = 0, binding = 0) uniform sampler2D heights;
layout(set = 0, binding = 1) uniform Pick { int component; };
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() {
    color = textureGather(heights, uv, component);
}
