#version 330
in vec4 parts;
out vec4 color;
void main() {
    vec2 w;
    vec2 f = modf(parts.xy, w);
    vec4 w4;
    color = vec4(f, w) + modf(parts, w4) + w4;
}
