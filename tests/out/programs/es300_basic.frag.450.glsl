#version 450
layout(location = 0) in vec3 v_normal;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 u_worldViewProjection;
    mat4 u_world;
    vec3 u_reverseLightDirection;
    vec4 u_color;
};
layout(location = 0) out vec4 outColor;
void main() {
    vec3 normal = normalize(v_normal);
    float light = dot(normal, u_reverseLightDirection);
    outColor = u_color;
    outColor.rgb *= light;
}
