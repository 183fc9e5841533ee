#version 330 core
#define FIRST 41
// From GLSL 330 on, the line after "#line N" is N; macros expand in the directive.
#line FIRST 2
out vec4 fragColor;
void main() {
    fragColor = vec4(float(__LINE__) * undeclared_scale);
}
