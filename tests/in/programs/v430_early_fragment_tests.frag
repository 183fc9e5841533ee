#version 430
// `layout(early_fragment_tests) in;` asks for the depth and stencil tests before the shader
// runs; WebGPU has no way to ask, so glint drops it, warning W0308.
layout(early_fragment_tests) in;
in vec3 normal;
out vec4 color;
void main() { color = vec4(normalize(normal) * 0.5 + 0.5, 1.0); }
