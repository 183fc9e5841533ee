#version 120
varying vec2 vUV;
uniform sampler2D uTex;
uniform vec4 uTint;
void main()
{
    gl_FragColor = texture2D(uTex, vUV) * uTint;
}
