#version 450
// The lecture's pass-through fragment shader, ported to GLSL 450 by hand.
layout(location = 0) in vec4 color;
layout(location = 0) out vec4 fragColor;

void main()
{
    fragColor = color;
}
