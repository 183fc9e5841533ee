#version 300 es
// GL_OVR_multiview2 (OpenGL ES): one draw renders every view, gl_ViewID_OVR says which;
// WebGPU draws one view a pass.
#extension GL_OVR_multiview2 : require
layout(num_views = 2) in;
uniform mat4 viewProjection[2];
in vec3 position;
void main() {
    gl_Position = viewProjection[gl_ViewID_OVR] * vec4(position, 1.0);
}
