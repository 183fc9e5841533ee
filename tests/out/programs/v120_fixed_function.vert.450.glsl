#version 450
layout(location = 0) in vec4 glint_gl_Vertex;
layout(location = 1) in vec3 glint_gl_Normal;
layout(location = 2) in vec4 glint_gl_Color;
layout(location = 3) in vec4 glint_gl_MultiTexCoord0;
layout(location = 4) in vec4 glint_gl_MultiTexCoord5;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat3 glint_gl_NormalMatrix;
    mat4 glint_gl_TextureMatrix[4];
    mat4 glint_gl_ModelViewProjectionMatrix;
};
layout(location = 0) out vec4 glint_gl_FrontColor;
layout(location = 1) out vec4 glint_gl_TexCoord[4];
layout(location = 5) out vec3 n;
void main()
{
    n = normalize(glint_gl_NormalMatrix * glint_gl_Normal);
    glint_gl_FrontColor = glint_gl_Color;
    glint_gl_TexCoord[0] = glint_gl_TextureMatrix[0] * glint_gl_MultiTexCoord0;
    glint_gl_TexCoord[1] = glint_gl_MultiTexCoord5;
    gl_Position = ( glint_gl_ModelViewProjectionMatrix * glint_gl_Vertex ) ;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
