#version 450
layout(location = 0) in vec4 p;
layout(location = 0) out vec4 glint_sample;
void main() { glint_sample = p; gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
