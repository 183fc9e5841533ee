#version 400 core
out vec4 c;
void main() {
    c = vec4(gl_SamplePosition, 0.0, 1.0);
}
