#version 450
// A push-constant block is std430 unless it says otherwise, as glslang lays it out (a vec3
// then a float share 16 bytes, a vec2 follows at 16).
layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 0) buffer Result { uint total; } result;
layout(push_constant) uniform Push {
    vec3 direction;
    float scale;
    vec2 offset;
    uint count;
} push;
void main() {
    result.total = uint(push.direction.x * push.scale + push.offset.y) + push.count;
}
