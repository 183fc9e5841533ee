#version 450
#extension GL_EXT_multiview : enable
// The view of a multiview draw: WebGPU draws one view a pass (E0329).
layout(set = 0, binding = 0) uniform Views { mat4 projection[2]; } views;
layout(location = 0) in vec3 position;
void main() {
    gl_Position = views.projection[gl_ViewIndex] * vec4(position, 1.0);
}
