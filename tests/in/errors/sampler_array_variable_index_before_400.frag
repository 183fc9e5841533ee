#version 330 core
uniform sampler2D uLayer[4];
uniform int uPick;
in vec2 vUv;
out vec4 fragColor;
void main() {
    fragColor = texture(uLayer[uPick], vUv);
}
