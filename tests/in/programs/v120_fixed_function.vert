#version 120
// The textbook generation: fixed-function matrices, attributes and varyings, ftransform().
varying vec3 n;
void main()
{
    n = normalize(gl_NormalMatrix * gl_Normal);
    gl_FrontColor = gl_Color;
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_MultiTexCoord5;
    gl_Position = ftransform();
}
