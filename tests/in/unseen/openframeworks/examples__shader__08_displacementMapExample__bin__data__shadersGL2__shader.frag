OF_GLSL_SHADER_HEADER

uniform sampler2D tex0;

varying vec2 texCoordVarying;

void main()
{
    gl_FragColor = texture2D(tex0, texCoordVarying);
}
