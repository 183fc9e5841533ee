#version 450
layout(location = 0) in vec4 weights;
layout(location = 0) out vec4 color;
void scale(inout float c, float k) { c *= k; }
void column(out vec3 c) { c = vec3(1.0, 0.5, 0.25); }
void main() {
    mat3 m = mat3(0.0);
    column(m[1]);
    color = weights;
    scale(color.a, 0.5);
    color.rgb += m[1];
}
