#version 330
// A vertex shader that never writes gl_Position (glslang takes it; GL leaves the position
// undefined): glint writes vec4(0.0) and warns (W0304).
in vec4 p;
out vec4 c;
void main() {
    c = p;
}
