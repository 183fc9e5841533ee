#version 450
layout(location = 0) in vec3 vWorld;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = vec4(fract(vWorld), 1.0);
}
