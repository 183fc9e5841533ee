#version 150
void main() {
    int i = 1.0;
    gl_Position = vec4(i);
}
