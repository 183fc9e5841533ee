#version 150
const float k = 1.0;
void main() {
    k = 2.0;
    gl_Position = vec4(k);
}
