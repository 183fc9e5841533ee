#version 450
const vec2 corners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
layout(location = 0) out vec2 uv;
layout(location = 1) flat out int corner;
void main() {
    float[3] scale = float[3](1.0, 1.0, 1.0);
    int order[3] = { 0, 1, 2 };
    corner = order[int(gl_VertexIndex) % 3];
    uv = corners[corner] * 0.5 + 0.5;
    gl_Position = vec4(corners[corner] * scale[corner], 0.0, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
