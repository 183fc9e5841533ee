#version 450
layout(location = 0) in vec4 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float a;
    float b;
    float c;
    vec3 dir;
    int count;
    vec4 tint;
};
void main() {
    gl_Position = p * (a + b + c) + vec4(dir * float(count), 0.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
