#version 450
// Push-constant members placed with layout(offset = N), as Vulkan programs split one range
// between stages (the vertex shader's matrix in bytes 0 to 63, the fragment shader's colour
// from 64): glint pads up to each offset, and the reflection lists the user's members alone.
layout(push_constant) uniform Push {
    layout(offset = 64) vec4 color;
    layout(offset = 96) float scale;
    float bias;
} push;
layout(location = 0) out vec4 outColor;
void main() { outColor = push.color * push.scale + push.bias; }
