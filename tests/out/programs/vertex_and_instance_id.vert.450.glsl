#version 450
layout(location = 0) in vec4 p;
layout(location = 0) out float shade;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 offsets[8];
};
void main() {
    shade = float(int(gl_VertexIndex)) * 0.01;
    gl_Position = p + offsets[int(gl_InstanceIndex)];
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
