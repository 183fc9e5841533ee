#version 330
uniform sampler1DShadow t;
in vec3 uv;
out vec4 c;
void main() { c = vec4(texture(t, uv)); }
