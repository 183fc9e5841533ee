#version 330
layout(std140) uniform;
#pragma parameter EXPOSURE "Exposure (stops)" 0.0 -4.0 4.0 0.5
uniform Camera {
    mat4 viewProjection;
    vec3 eye;
    float exposure;
};
in vec3 toEye;
out vec4 color;
void main() {
    color = vec4(normalize(toEye) * exp2(exposure), 1.0);
}
