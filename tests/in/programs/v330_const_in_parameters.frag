#version 330
in float shade;
out vec4 color;
vec4 grey(const in float v, const in float alpha) { return vec4(vec3(v), alpha); }
void main() {
    color = grey(shade, 1.0);
}
