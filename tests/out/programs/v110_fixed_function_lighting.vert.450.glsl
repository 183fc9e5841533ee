#version 450
layout(location = 0) in vec4 glint_gl_Vertex;
layout(location = 1) in vec3 glint_gl_Normal;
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
struct glint_gl_FogParameters {
    vec4 color;
    float density;
    float start;
    float end;
    float scale;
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
layout(location = 0) out vec4 glint_gl_FrontColor;
layout(location = 1) out vec4 glint_gl_BackColor;
layout(location = 2) out vec4 glint_gl_FrontSecondaryColor;
layout(location = 2) in vec4 glint_gl_SecondaryColor;
layout(location = 3) out float glint_gl_FogFragCoord;
    vec4 glint_gl_ClipVertex ;
layout(location = 4) out vec3 normal;
layout(location = 5) out vec3 eyePos;
void main()
{
    vec4 eye = glint_gl_ModelViewMatrix * glint_gl_Vertex;
    eyePos = eye.xyz;
    normal = normalize(glint_gl_NormalMatrix * glint_gl_Normal);
    vec3 n = normal;

    vec4 color = glint_gl_FrontMaterial.emission + glint_gl_LightModel.ambient * glint_gl_FrontMaterial.ambient;

    vec3 l0 = normalize(vec3(glint_gl_LightSource[0].position));
    float d0 = max(dot(n, l0), 0.0);
    color += glint_gl_FrontLightProduct[0].ambient + glint_gl_FrontLightProduct[0].diffuse * d0;
    if (d0 > 0.0) {
        float s0 = pow(max(dot(n, normalize(glint_gl_LightSource[0].halfVector.xyz)), 0.0), glint_gl_FrontMaterial.shininess);
        color += glint_gl_FrontLightProduct[0].specular * s0;
    }

    vec3 toLight = glint_gl_LightSource[1].position.xyz - eye.xyz;
    float dist = length(toLight);
    vec3 l1 = toLight / max(dist, 1e-6);
    float spot = dot(-l1, normalize(glint_gl_LightSource[1].spotDirection));
    float att = 0.0;
    if (spot >= glint_gl_LightSource[1].spotCosCutoff) {
        att = pow(spot, glint_gl_LightSource[1].spotExponent)
            / (glint_gl_LightSource[1].constantAttenuation
               + glint_gl_LightSource[1].linearAttenuation * dist
               + glint_gl_LightSource[1].quadraticAttenuation * dist * dist);
    }
    color += att * glint_gl_LightSource[1].diffuse * glint_gl_FrontMaterial.diffuse * max(dot(n, l1), 0.0);

    glint_gl_FrontColor = color;

    glint_gl_BackColor = glint_gl_BackMaterial.diffuse * glint_gl_BackLightProduct[0].diffuse;
    glint_gl_FrontSecondaryColor = glint_gl_SecondaryColor;
    eyePos += (glint_gl_ModelViewMatrixInverse * eye).xyz * 0.0;
    glint_gl_FogFragCoord = abs(eye.z);
    glint_gl_ClipVertex = eye;
    gl_Position = ( glint_gl_ModelViewProjectionMatrix * glint_gl_Vertex ) ;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
