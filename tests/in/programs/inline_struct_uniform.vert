#version 150
in vec4 p;
uniform struct Fog { vec3 color; float density; } fog;
out vec4 c;
void main() {
    Fog f = fog;
    c = vec4(f.color, fog.density);
    gl_Position = p;
}
