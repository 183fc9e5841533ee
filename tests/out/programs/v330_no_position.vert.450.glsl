#version 450
layout(location = 0) in vec4 p;
layout(location = 0) out vec4 c;
void main() { gl_Position = vec4(0.0);
    c = p;
}
