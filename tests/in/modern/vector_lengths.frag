#version 450
// `.length()` of a vector or a matrix (GLSL 4.60, 5.9): the number of its components or
// columns, a constant int; here of a block member's element, a local, a matrix and a
// parameter, as a loop bound, in arithmetic and as an array size's expression.
layout(set = 0, binding = 0) uniform Lights {
    vec4 lights[4];
    mat3x4 basis;
} ubo;
layout(location = 0) in vec3 normal;
layout(location = 0) out vec4 color;

float sum(vec2 v) {
    float s = 0.0;
    for (int i = 0; i < v.length(); i++) {
        s += v[i];
    }
    return s;
}

void main() {
    vec4 acc = vec4(0.0);
    for (int i = 0; i < ubo.lights[i].length(); i++) {
        acc += ubo.lights[i];
    }
    ivec3 n = ivec3(normal.length(), ubo.basis.length(), ubo.basis[0].length());
    color = acc * float(n.x + n.y + n.z) + sum(normal.xy);
}
