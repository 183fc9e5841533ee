#version 330
in vec2 vUV;
out vec4 fragColor;
uniform sampler2D uTex;
layout(std140) uniform Material {
    vec4 tint;
    float gain;
} material;
void main()
{
    fragColor = texture(uTex, vUV) * material.tint * material.gain;
}
