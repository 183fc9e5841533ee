#version 450
layout(location = 0) in vec4 position;
layout(location = 1) in vec3 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
};
layout(location = 0) noperspective out vec3 Shading__tint;
layout(location = 1) out float Shading__depth;
layout(location = 2) flat out int Ids__instance;
void main()
{
    Shading__tint = color;
    Shading__depth = position.z;
    Ids__instance = int(gl_InstanceIndex);
    gl_Position = mvp * position;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
