#version 450
// A deferred renderer's composition pass reads the G-buffer as subpass inputs
// (GL_KHR_vulkan_glsl). WebGPU has no subpasses: each input becomes the texture of its
// attachment, read at this fragment's own pixel (texelFetch at ivec2(gl_FragCoord.xy)), which
// is what subpassLoad reads; the multisampled one takes its sample index (W0311 each).
layout (input_attachment_index = 0, set = 0, binding = 0) uniform subpassInput inputPosition;
layout (input_attachment_index = 1, set = 0, binding = 1) uniform subpassInput inputNormal;
layout (input_attachment_index = 2, set = 0, binding = 2) uniform usubpassInputMS inputMaterial;
layout (set = 0, binding = 3) uniform Light { vec4 position; vec4 color; } light;
layout (location = 0) out vec4 outColor;
void main() {
    vec3 p = subpassLoad(inputPosition).rgb;
    vec3 n = normalize(subpassLoad(inputNormal).rgb);
    uint material = subpassLoad(inputMaterial, 0).r + subpassLoad(inputMaterial, 1).r;
    vec3 l = normalize(light.position.xyz - p);
    outColor = vec4(light.color.rgb * max(dot(n, l), 0.0) * float(material & 1u), 1.0);
}
