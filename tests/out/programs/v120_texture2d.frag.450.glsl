#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec2 v_uv;
layout(set = 0, binding = 1) uniform texture2D diffuseMap;
layout(set = 0, binding = 2) uniform sampler diffuseMap_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 mvp;
    float height;
    vec3 lightColor;
};
void main() {
    vec4 c = texture(sampler2D(diffuseMap, diffuseMap_sampler), v_uv);
    vec4 p = textureProj(sampler2D(diffuseMap, diffuseMap_sampler), vec3(v_uv, 1.0));
    fragColor = vec4(c.rgb * lightColor, c.a) + 0.0 * p;
}
