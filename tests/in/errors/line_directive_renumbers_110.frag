#version 110
// Generated code often renumbers its lines: diagnostics follow #line, as glslang's do
// (before GLSL 330 the line after "#line N" is N + 1).
#line 99
void main() {
    gl_FragColor = vec4(undeclared_colour, 1.0);
}
