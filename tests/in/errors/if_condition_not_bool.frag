#version 150
out vec4 o;
void main() {
    float x = 1.0;
    if (x) o = vec4(1.0);
}
