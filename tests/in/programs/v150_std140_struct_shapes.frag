#version 150
struct S { float a; };
struct Quad { float a, b, c, d; };
layout(std140) uniform Lights {
    float count;
    S first;
    vec2 k;
    Quad q0;
    S more[2];
    float tail;
} lights;
uniform float gain;
uniform S fs;
in float o;
out vec4 color;
void main() {
    float l = lights.count + lights.first.a + lights.k.y + lights.q0.c + lights.more[1].a + lights.tail;
    color = vec4(o * gain + fs.a + l);
}
