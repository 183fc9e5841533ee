#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec4 c;
layout(set = 0, binding = 1) uniform texture2D t;
layout(set = 0, binding = 2) uniform sampler t_sampler;
void main() { fragColor = c * texture(sampler2D(t, t_sampler), vec2(0.5)); }
