#version 140
in vec4 p;
out float shade;
uniform vec4 offsets[8];
void main() {
    shade = float(gl_VertexID) * 0.01;
    gl_Position = p + offsets[gl_InstanceID];
}
