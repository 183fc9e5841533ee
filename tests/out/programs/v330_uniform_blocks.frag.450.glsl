#version 450
layout(std140, set = 0, binding = 2) uniform Object { mat4 model; vec4 tint; } object;
layout(location = 0) in vec4 vTint;
layout(location = 0) out vec4 frag;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float time;
};
void main() {
    frag = vTint + object.tint * sin(time);
}
