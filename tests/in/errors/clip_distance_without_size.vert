#version 330 core
in vec4 p;
uniform vec4 planes[2];
void main() {
    gl_Position = p;
    for (int i = 0; i < 2; i++)
        gl_ClipDistance[i] = dot(p, planes[i]);
}
