#version 310 es
// A prototype (GLSL ES 3.10, 6.1.2) lets main call a function defined after it, whose body
// calls functions declared before it and defined after it, one of them with out parameters:
// the calls, not the order written, decide which function naga is given first.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Values {
    float values[];
};

float shaped(float x);
float twice(float x);
void split(float x, out float lo, out float hi);

void main() {
    uint i = gl_GlobalInvocationID.x;
    values[i] = shaped(values[i]);
}

float shaped(float x) {
    float lo;
    float hi;
    split(twice(x), lo, hi);
    return lo + hi * 0.5;
}

void split(float x, out float lo, out float hi) {
    lo = floor(x);
    hi = fract(x);
}

float twice(float x) {
    return x * 2.0;
}
