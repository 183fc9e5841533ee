#version 450
float glint_modf(float x, out float i) { i = trunc(x); return x - i; }
vec2 glint_modf(vec2 x, out vec2 i) { i = trunc(x); return x - i; }
vec3 glint_modf(vec3 x, out vec3 i) { i = trunc(x); return x - i; }
vec4 glint_modf(vec4 x, out vec4 i) { i = trunc(x); return x - i; }
layout(location = 0) in vec4 parts;
layout(location = 0) out vec4 color;
void main() {
    vec2 w;
    vec2 f = glint_modf(parts.xy, w);
    vec4 w4;
    color = vec4(f, w) + glint_modf(parts, w4) + w4;
}
