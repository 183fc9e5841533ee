#version 450
layout(location = 0) in vec4 position;
void main() { gl_Position = position;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
