#version 130
in float height;
out vec4 color;
uniform vec4 low;
uniform vec4 high;
void main() {
    switch (int(height * 3.0)) {
        case 0: color = low; break;
        case 1: color = mix(low, high, 0.5); break;
        default: color = high; break;
    }
    if (height < 0.0) discard;
}
