#version 450
// An array inside a struct the push-constant block holds: WGSL's immediate data holds none.
layout(local_size_x = 1) in;
struct Cull { mat4 view; float planes[4]; };
layout(push_constant) uniform Push { Cull cull; } push;
layout(std430, binding = 0) buffer Out { float result; };
void main() { result = push.cull.planes[1]; }
