#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec4 glint_gl_FrontColor;
layout(location = 1) in vec4 glint_gl_TexCoord[4];
layout(location = 5) in vec3 n;
layout(set = 0, binding = 1) uniform texture2D tex;
layout(set = 0, binding = 2) uniform sampler tex_sampler;
void main()
{
    fragColor = glint_gl_FrontColor * texture(sampler2D(tex, tex_sampler), glint_gl_TexCoord[0].st) * max(n.z, 0.0);
}
