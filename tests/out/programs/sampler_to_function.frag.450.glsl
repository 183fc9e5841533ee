#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec2 uv;
layout(set = 0, binding = 0) uniform texture2D base;
layout(set = 0, binding = 1) uniform sampler base_sampler;
layout(set = 0, binding = 2) uniform texture2D detail;
layout(set = 0, binding = 3) uniform sampler detail_sampler;
vec4 blur(texture2D tex, sampler tex_sampler, vec2 at, float r);
vec4 sample3(texture2D tex, sampler tex_sampler, vec2 at) {
    return blur(tex, tex_sampler, at, 1.0) + texture(sampler2D(tex, tex_sampler), at);
}
vec4 blur(texture2D tex, sampler tex_sampler, vec2 at, float r) {
    return (texture(sampler2D(tex, tex_sampler), at + vec2(r, 0.0)) + texture(sampler2D(tex, tex_sampler), at - vec2(r, 0.0))) * 0.5;
}
void main() {
    fragColor = sample3(base, base_sampler, uv) * sample3(detail, detail_sampler, uv * 4.0);
}
