#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec4 glint_gl_FrontColor;
    struct glint_gl_FogParameters { vec4 color ; float density ; float start ; float end ; float scale ; } ;
struct glint_gl_MaterialParameters {
    vec4 emission;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    float shininess;
};
struct glint_gl_LightModelParameters {
    vec4 ambient;
};
struct glint_gl_LightSourceParameters {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 position;
    vec4 halfVector;
    vec3 spotDirection;
    float spotExponent;
    float spotCutoff;
    float spotCosCutoff;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
};
struct glint_gl_LightProducts {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
};
struct glint_gl_LightModelProducts {
    vec4 sceneColor;
};
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 glint_gl_ModelViewMatrix;
    mat3 glint_gl_NormalMatrix;
    glint_gl_MaterialParameters glint_gl_FrontMaterial;
    glint_gl_LightModelParameters glint_gl_LightModel;
    glint_gl_LightSourceParameters glint_gl_LightSource[8];
    glint_gl_LightProducts glint_gl_FrontLightProduct[8];
    glint_gl_MaterialParameters glint_gl_BackMaterial;
    glint_gl_LightProducts glint_gl_BackLightProduct[8];
    mat4 glint_gl_ModelViewMatrixInverse;
    mat4 glint_gl_ModelViewProjectionMatrix;
    glint_gl_FogParameters glint_gl_Fog;
    glint_gl_LightModelProducts glint_gl_FrontLightModelProduct;
};
layout(location = 3) in float glint_gl_FogFragCoord;
layout(location = 2) in vec4 glint_gl_FrontSecondaryColor;
    const int glint_gl_MaxLights = 8 ;
layout(location = 4) in vec3 normal;
layout(location = 5) in vec3 eyePos;
void main()
{
    float linear = clamp((glint_gl_Fog.end - glint_gl_FogFragCoord) * glint_gl_Fog.scale, 0.0, 1.0);
    float expo = exp(-glint_gl_Fog.density * glint_gl_FogFragCoord);
    float f = min(linear, expo);
    vec4 lit = glint_gl_FrontColor + glint_gl_FrontSecondaryColor + glint_gl_FrontLightModelProduct.sceneColor * 0.0
        + vec4(normalize(normal) + eyePos, 0.0) * 0.0;
    for (int i = 0; i < glint_gl_MaxLights; i++) {
        lit += glint_gl_LightSource[i].ambient * 0.0;
    }
    fragColor = mix(glint_gl_Fog.color, lit, f);
}
