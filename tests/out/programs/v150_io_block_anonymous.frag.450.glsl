#version 450
layout(location = 0) noperspective in vec3 Shading__tint;
layout(location = 1) in float Shading__depth;
layout(location = 2) flat in int Ids__instance;
layout(location = 0) out vec4 outColor;
void main()
{
    vec3 c = Shading__tint;
    {

        float depth = 0.5;
        c *= depth;
    }
    outColor = vec4(c * Shading__depth, float(Ids__instance));
}
