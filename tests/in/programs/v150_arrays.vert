#version 150
in vec4 p;
uniform float weights[4];
uniform vec2 offsets[3];
uniform vec3 dirs[2];
uniform vec4 colors[2];
uniform int ids[3];
uniform mat2 rots[2];
uniform bool flags[2];
void main() {
    float w = 0.0;
    for (int k = 0; k < 4; k++) w += weights[k];
    vec2 o = offsets[0] + offsets[gl_VertexID % 3] + rots[1] * offsets[2];
    vec3 d = dirs[1] * float(ids[2]);
    float f = flags[1] ? 1.0 : 0.0;
    gl_Position = p * w + vec4(o, d.x, f) + colors[1];
}
