#version 150
void main() {
    float x = 1.0;
    float x = 2.0;
    gl_Position = vec4(x);
}
