#version 460 core
in vec3 fragColor;
out vec4 outColor;
uniform float gamma;
void main() {
    outColor = vec4(pow(fragColor, vec3(1.0 / gamma)), 1.0);
}
