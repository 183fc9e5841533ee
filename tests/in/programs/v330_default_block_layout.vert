#version 330
// GLSL 4.4.5: a layout qualifier on `uniform` alone sets the default for the blocks after it
// and declares nothing; the last one wins. shared and packed lay out as std140 here,
// column_major is the default.
layout(shared) uniform;
layout(std140, column_major) uniform;
#pragma parameter EXPOSURE "Exposure (stops)" 0.0 -4.0 4.0 0.5
#pragma optimize(on)
uniform Camera {
    mat4 viewProjection;
    vec3 eye;
    float exposure;
};
layout(location = 0) in vec3 position;
out vec3 toEye;
void main() {
    toEye = eye - position;
    gl_Position = viewProjection * vec4(position, 1.0);
}
