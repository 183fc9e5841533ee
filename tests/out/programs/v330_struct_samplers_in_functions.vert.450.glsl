#version 450
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
struct Material {
    float shininess;
};
struct Layer {
    vec2 scale;
};
struct glint_std140_Material {
    float shininess;
    float glint_pad0; float glint_pad1; float glint_pad2; 
};
Material glint_load_Material(glint_std140_Material v) {
    Material r;
    r.shininess = v.shininess;
    return r;
}
struct glint_std140_Layer {
    vec2 scale;
    float glint_pad0; float glint_pad1; 
};
Layer glint_load_Layer(glint_std140_Layer v) {
    Layer r;
    r.scale = v.scale;
    return r;
}
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    glint_std140_Material material;
    glint_std140_Layer layers[2];
    vec3 uLightPos;
    vec3 uViewPos;
};
Layer glint_at_layers(int i) {
    return glint_load_Layer(layers[i]);
}
layout(location = 0) out vec3 vWorld;
layout(location = 1) out vec3 vNormal;
layout(location = 2) out vec2 vUv;
void main() {
    vec4 world = uModel * vec4(aPos, 1.0);
    vWorld = world.xyz;
    vNormal = mat3(uModel) * aNormal;
    vUv = aUv;
    gl_Position = uViewProjection * world;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
