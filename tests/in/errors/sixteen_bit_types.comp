#version 450
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
// A 16-bit float vector: WGSL's scalars are 32-bit (E0305, as double precision).
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { vec4 values[]; };
void main() {
    f16vec4 half_value = f16vec4(values[gl_GlobalInvocationID.x]);
    values[gl_GlobalInvocationID.x] = vec4(half_value) * 2.0;
}
