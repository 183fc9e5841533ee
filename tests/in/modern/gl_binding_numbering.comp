#version 430
// GL numbers image units and texture units apart: an image and a sampler may both say
// `binding = 0` (glslang -l takes it). A WebGPU bind group numbers them together, so the one
// claimed second moves to a free binding, warning W0405.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0, rgba8) uniform writeonly image2D result;
layout(binding = 0) uniform sampler2D source;
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    imageStore(result, p, textureLod(source, (vec2(p) + 0.5) / vec2(imageSize(result)), 0.0));
}
