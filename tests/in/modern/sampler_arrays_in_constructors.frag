#version 450
// Arrays of separate textures and samplers, indexed by a value inside Vulkan's combined
// sampler constructor (a sample choosing its filter by a uniform, or its texture by a flat
// input): each element is a binding of its own, and the call becomes a choice among the
// calls, one per element (WebGPU's binding arrays are not core).
layout (set = 0, binding = 0) uniform texture2D textures[2];
layout (set = 0, binding = 2) uniform sampler samplers[3];
layout (set = 0, binding = 5) uniform Params { int samplerIndex; float lodBias; } params;
layout (location = 0) in vec2 inUV;
layout (location = 1) flat in int inTexture;
layout (location = 0) out vec4 outColor;
void main() {
    outColor = texture(sampler2D(textures[inTexture], samplers[params.samplerIndex]), inUV, params.lodBias);
}
