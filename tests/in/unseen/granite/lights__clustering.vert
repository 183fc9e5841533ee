#version 450
layout(location = 0) in vec2 Position;
layout(location = 0) out vec4 vClip;

layout(std140, set = 0, binding = 0) uniform Transforms
{
    mat4 inverse_view_projection;
};

void main()
{
    gl_Position = vec4(Position, 0.0, 1.0);
    vClip = inverse_view_projection * vec4(Position, 0.0, 1.0);
}