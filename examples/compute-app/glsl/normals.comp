#version 450
// Normalizes an array of vec3 in place: a runtime-sized array whose elements are 16 bytes
// apart (std430 aligns a vec3 as a vec4), for the generated element type to match.
layout(local_size_x = 64) in;

layout(std430, binding = 0) buffer Normals {
    vec3 normals[];
};

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < uint(normals.length())) {
        normals[i] = normalize(normals[i]);
    }
}
