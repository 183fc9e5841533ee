#version 450
// A vertex shader reading a storage buffer and a storage image declared without `readonly`:
// WebGPU's vertex stage may only read storage, so glint makes both read-only (the shader
// never writes them).
layout(set = 0, binding = 0) buffer Transforms { mat4 models[]; } transforms;
layout(set = 0, binding = 1, r32f) uniform image2D heights;
layout(location = 0) in vec3 position;
void main() {
    float h = imageLoad(heights, ivec2(gl_VertexIndex, 0)).r;
    gl_Position = transforms.models[gl_InstanceIndex] * vec4(position + vec3(0.0, h, 0.0), 1.0);
}
