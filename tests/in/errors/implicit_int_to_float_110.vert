#version 110
void main() {
    float f = 1;
    gl_Position = vec4(f);
}
