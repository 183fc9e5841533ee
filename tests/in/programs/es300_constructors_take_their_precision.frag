#version 300 es
// No default float precision: every declaration says its own, and constructors take theirs
// from their arguments (GLSL ES 3.00, 4.5.2), as glslang reads them.
uniform highp float k;
in highp vec2 uv;
out highp vec4 color;
highp float twice(highp float x) { return x * 2.0; }
void main() {
    highp float x = k;
    color = vec4(uv, twice(x), 1.0) * vec4(0.5);
}
