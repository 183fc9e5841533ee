#version 430
// GLSL 4.60, 4.1.9: an array declared without a size takes its initializer's. An integer
// vertex output needs no `flat` here (GLSL asks it of the fragment input).
const vec2 corners[] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
layout(location = 0) out vec2 uv;
layout(location = 1) out int corner;
void main() {
    float[] scale = float[3](1.0, 1.0, 1.0);
    int order[] = { 0, 1, 2 };
    corner = order[gl_VertexID % 3];
    uv = corners[corner] * 0.5 + 0.5;
    gl_Position = vec4(corners[corner] * scale[corner], 0.0, 1.0);
}
