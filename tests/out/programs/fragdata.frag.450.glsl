#version 450
layout(location = 0) out vec4 fragData0;
layout(location = 1) out vec4 fragData1;
layout(location = 0) in vec3 n;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 albedo;
};
void main() {
    fragData0 = albedo;
    fragData1 = vec4(normalize(n) * 0.5 + 0.5, 1.0);
}
