#version 120
// Two point lights, Lambert, on a texture (or white): `texture2D`, `gl_FragColor`, a loop over
// a uniform array, a bool uniform and an included helper.
#include "common.glsl"
varying vec3 vWorld;
varying vec3 vNormal;
varying vec2 vUV;
uniform vec3 uLightPos[2];
uniform vec3 uLightColor[2];
uniform vec3 uAmbient;
uniform bool uUseTexture;
uniform sampler2D uTex;
void main()
{
    vec3 base = uUseTexture ? texture2D(uTex, vUV).rgb : vec3(1.0);
    vec3 n = normalize(vNormal);
    vec3 c = uAmbient * base;
    for (int i = 0; i < 2; ++i)
        c += lambert(n, uLightPos[i] - vWorld) * uLightColor[i] * base;
    gl_FragColor = vec4(c, 1.0);
}
