#version 330 core
in vec3 vWorld;
out vec4 fragColor;
void main() {
    fragColor = vec4(fract(vWorld), 1.0);
}
