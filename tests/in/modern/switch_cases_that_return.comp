#version 450
// Switch cases that end in `return` (or `continue`) do not fall through, whether or not a
// `break` follows: WGSL's switch, which has no fall-through, takes them.
layout(local_size_x = 64) in;
layout(std430, binding = 0) buffer Data { uint values[]; };
uint corners(uint config) {
    switch (config) {
    case 1u:
        return 3u;
    case 2u:
    case 3u:
        if (config == 2u) {
            return 4u;
        } else {
            return 5u;
        }
    default:
        return 0u;
    }
}
void main() {
    uint i = gl_GlobalInvocationID.x;
    for (uint k = 0u; k < 2u; k++) {
        switch (values[i] + k) {
        case 7u:
            continue;
        default:
            values[i] = corners(values[i]);
        }
    }
}
