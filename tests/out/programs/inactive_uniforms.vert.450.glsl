#version 450
layout(location = 0) in vec4 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 used;
    vec4 unusedVert;
    float unusedScale;
    vec3 unusedFrag;
};
void main() { gl_Position = p + used;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
