#version 330 core
// A vector constructed from a scalar bool (GLSL 3.30, 5.4.1: each component 1.0 or 0.0 as
// the bool is true or false): a bool uniform, a local, a comparison, a logical expression and
// a negation in brackets; and dot() of two floats (genType: their product), of a parameter,
// a uniform, a literal and an expression. A bvec argument converts component by component.
uniform bool highlighted;
uniform bvec2 mask;
uniform float threshold;
in float height;
out vec4 color;

float weight(float h) {
    return dot(h, 0.5) + dot(h + 1.0, h);
}

void main() {
    bool above = height > threshold;
    vec3 tint = vec3(highlighted) * 0.5 + vec3(above) * 0.25;
    ivec2 steps = ivec2(height < 0.0 || highlighted);
    vec4 lit = vec4(!(height < threshold));
    vec2 masked = vec2(mask);
    float d = dot(height, height) + dot(threshold, 2.0);
    color = vec4(tint, 1.0) * lit + vec4(masked, float(steps.x), d * weight(height));
}
