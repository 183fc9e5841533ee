#version 450
layout(local_size_x = 1) in;
layout(push_constant) uniform Push { float weights[4]; } push;
layout(std430, binding = 0) buffer Out { float result; };
void main() { result = push.weights[1]; }
