#version 450
layout(location = 0) in float shade;
layout(location = 0) out vec4 color;
vec4 grey(const float v, const float alpha) { return vec4(vec3(v), alpha); }
void main() {
    color = grey(shade, 1.0);
}
