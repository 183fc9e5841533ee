#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in float fog;
void main() {
    fragColor = mix(vec4(0.5, 0.6, 0.7, 1.0), vec4(1.0), fog);
}
