#version 150
void main() {
    vec4 c = vec3(1.0);
    gl_Position = c;
}
