#version 330
// `const in` parameters (GLSL 4.60, 6.1.1: `const` may qualify an `in` parameter, and `in
// const` is the same from GLSL 4.20 on); naga takes `const` alone.
in vec4 position;
out float shade;
float halve(const in float x) { return x * 0.5; }
vec2 offset(const vec2 v, in float by) { return v + vec2(by); }
void main() {
    shade = halve(position.z) + offset(position.xy, 1.0).x;
    gl_Position = position;
}
