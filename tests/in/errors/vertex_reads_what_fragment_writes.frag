#version 430
layout(std430, binding = 0) buffer Counters { vec4 tint; float hits; } counters;
out vec4 color;
void main() {
    color = counters.tint;
    counters.hits += 1.0;
}
