#version 450
layout(location = 0) in vec4 c;
layout(location = 0) out vec4 color;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float k;
};
float weight(vec4 glint_arg0, float glint_arg1);
vec3 pick(float x) {
    if (x > 0.5)
        return vec3(1.0, 0.0, 0.0);
    else if (x > 0.25)
        return vec3(0.0, 1.0, 0.0); { vec3 glint_undefined; return glint_undefined; }
}
vec3 shade(float x) {
    if (x > 0.75)
        return vec3(0.0, 0.0, 1.0);if (true) 
    discard; { vec3 glint_undefined; return glint_undefined; }
}
void main() {
    color = vec4((pick(k) + shade(k)) * weight(c, k), 1.0);
}
float weight(vec4 v, float s) { return dot(v, vec4(s)); }
