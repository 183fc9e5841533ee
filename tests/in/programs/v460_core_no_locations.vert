#version 460 core
in vec3 inPos;
in vec3 inColor;
out vec3 fragColor;
uniform mat4 mvp;
void main() {
    fragColor = inColor;
    gl_Position = mvp * vec4(inPos, 1.0);
}
