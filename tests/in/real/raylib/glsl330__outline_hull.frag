#version 330

out vec4 finalColor;

void main() {
    finalColor = vec4(0.05, 0.05, 0.05, 1.0);
}
