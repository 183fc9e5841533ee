#version 450
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vTexCoord;
layout(location = 0) out vec3 fN;
layout(location = 1) out vec3 fPos;
layout(location = 2) out vec2 fUV;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 ModelView;
    mat4 Projection;
    vec4 LightPosition;
    vec4 AmbientProduct;
    vec4 SpecularProduct;
    float Shininess;
};
void main() {
    fN = mat3(ModelView) * vNormal;
    fPos = (ModelView * vPosition).xyz;
    fUV = vTexCoord;
    gl_Position = Projection * ModelView * vPosition;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
