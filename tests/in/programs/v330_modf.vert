#version 330
// modf(x, out i) (GLSL 4.60, 8.3): the fractional part, the whole part through i, both with
// the sign of x, for float and each vector size; naga's front end takes no output argument.
in vec4 position;
out vec4 parts;
void main() {
    float whole;
    float frac = modf(position.x * 3.5, whole);
    vec3 wholes;
    vec3 fracs = modf(position.xyz * -2.25, wholes);
    vec4 v = vec4(0.0);
    float f2 = modf(position.w, v.y);
    parts = vec4(frac + whole, fracs + wholes) + v + vec4(f2);
    gl_Position = position;
}
