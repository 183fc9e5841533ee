#version 450
float glint_modf(float x, out float i) { i = trunc(x); return x - i; }
vec2 glint_modf(vec2 x, out vec2 i) { i = trunc(x); return x - i; }
vec3 glint_modf(vec3 x, out vec3 i) { i = trunc(x); return x - i; }
vec4 glint_modf(vec4 x, out vec4 i) { i = trunc(x); return x - i; }
layout(location = 0) in vec4 position;
layout(location = 0) out vec4 parts;
void main() {
    float whole;
    float frac = glint_modf(position.x * 3.5, whole);
    vec3 wholes;
    vec3 fracs = glint_modf(position.xyz * -2.25, wholes);
    vec4 v = vec4(0.0);
    float f2 = glint_modf(position.w, v.y);
    parts = vec4(frac + whole, fracs + wholes) + v + vec4(f2);
    gl_Position = position;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
