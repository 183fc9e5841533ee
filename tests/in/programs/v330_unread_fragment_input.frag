#version 330
in vec3 normal;
in vec2 texCoordVarying;
out vec4 color;
void main() {
    color = vec4(normalize(normal), 1.0);
}
