#version 330
in vec4 tint;
out vec4 color;
void main() {
    bvec3 bad = isnan(tint.rgb);
    color = any(bad) || isinf(tint.a) ? vec4(0.0) : tint;
}
