#version 330
// Prototypes with unnamed parameters, and a non-void function that can fall off its end
// (GLSL allows both; naga refused them).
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
void main() {
    color = vec4(pick(k) * weight(c, k), 1.0);
}
float weight(vec4 v, float s) { return dot(v, vec4(s)); }
