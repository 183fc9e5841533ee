#version 450
layout(location = 0) in vec4 vPosition;
layout(location = 1) in vec3 vNormal;
layout(location = 0) out vec3 fN;
layout(location = 1) out vec3 fE;
layout(location = 2) out vec3 fL;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 ModelView;
    vec4 LightPosition;
    mat4 Projection;
    vec4 AmbientProduct;
    vec4 DiffuseProduct;
    vec4 SpecularProduct;
    float Shininess;
};
void main() {
    fN = (ModelView * vec4(vNormal, 0.0)).xyz;
    fE = -(ModelView * vPosition).xyz;
    fL = LightPosition.xyz;
    if (LightPosition.w != 0.0) fL = LightPosition.xyz - (ModelView * vPosition).xyz;
    gl_Position = Projection * ModelView * vPosition;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
