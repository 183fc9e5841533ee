#version 330 core
// `index = 0` is every output's default and asks for nothing: it is left out. With an output
// at `index = 1` the program blends two sources (dual-source blending), which WebGPU has as
// an optional feature (W0312); the outputs keep their indices.
layout(location = 0, index = 0) out vec4 color;
layout(location = 0, index = 1) out vec4 coverage;
uniform vec4 tint;
void main() { color = tint; coverage = vec4(tint.a); }
