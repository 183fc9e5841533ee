#version 300 es
// texture() of an integer sampler (GLSL ES 3.00, 8.8): WGSL samples float textures only.
precision highp float;
precision highp usampler2D;
uniform usampler2D counts;
in vec2 uv;
out vec4 color;
void main() {
    color = vec4(texture(counts, uv)) / 255.0;
}
