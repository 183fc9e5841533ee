#version 450
layout(location = 0) in vec4 position;
layout(location = 0) out float shade;
float halve(const float x) { return x * 0.5; }
vec2 offset(const vec2 v, in float by) { return v + vec2(by); }
void main() {
    shade = halve(position.z) + offset(position.xy, 1.0).x;
    gl_Position = position;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
