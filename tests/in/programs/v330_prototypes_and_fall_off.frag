#version 330
// Prototypes with unnamed parameters, and a non-void function that can fall off its end
// (GLSL allows both; naga refused them), and one that ends in `discard` (WGSL's discard does
// not end a function: tint wants the return that follows it).
in vec4 c;
out vec4 color;
uniform float k;
float weight(vec4, float);
vec3 pick(float x) {
    if (x > 0.5)
        return vec3(1.0, 0.0, 0.0);
    else if (x > 0.25)
        return vec3(0.0, 1.0, 0.0);
}
vec3 shade(float x) {
    if (x > 0.75)
        return vec3(0.0, 0.0, 1.0);
    discard;
}
void main() {
    color = vec4((pick(k) + shade(k)) * weight(c, k), 1.0);
}
float weight(vec4 v, float s) { return dot(v, vec4(s)); }
