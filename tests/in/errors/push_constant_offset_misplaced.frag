#version 450
// Members placed with layout(offset = N) where std430 cannot put them: not a multiple of the
// member's alignment (as glslang's error), and before the end of the member before it (glslang
// takes that for Vulkan; WGSL lays a struct's members out in order, so glint cannot).
layout(push_constant) uniform Push {
    vec4 a;
    layout(offset = 32) vec4 color;
    layout(offset = 36) vec4 c2;
    layout(offset = 48) float late;
    layout(offset = 40) float early;
} push;
layout(location = 0) out vec4 outColor;
void main() { outColor = push.color + push.a + push.c2 * push.late * push.early; }
