#version 330
#extension GL_ARB_shading_language_420pack : require
// Two samplers on one texture unit: GL takes it (both read the unit's texture); a WebGPU bind
// group holds one resource at each binding.
uniform sampler2D albedo;
layout(binding = 1) uniform sampler2D base;
layout(binding = 1) uniform sampler2D detail;
in vec2 uv;
out vec4 color;
void main() { color = texture(base, uv) * texture(detail, uv) + texture(albedo, uv); }
