#version 120
varying vec3 n;
uniform sampler2D tex;
void main()
{
    gl_FragColor = gl_Color * texture2D(tex, gl_TexCoord[0].st) * max(n.z, 0.0);
}
