#version 110
// Linear and exponential fog from the fixed-function fog state, over the lit colour.
varying vec3 normal;
varying vec3 eyePos;

void main()
{
    float linear = clamp((gl_Fog.end - gl_FogFragCoord) * gl_Fog.scale, 0.0, 1.0);
    float expo = exp(-gl_Fog.density * gl_FogFragCoord);
    float f = min(linear, expo);
    vec4 lit = gl_Color + gl_SecondaryColor + gl_FrontLightModelProduct.sceneColor * 0.0
        + vec4(normalize(normal) + eyePos, 0.0) * 0.0;
    for (int i = 0; i < gl_MaxLights; i++) {
        lit += gl_LightSource[i].ambient * 0.0;
    }
    gl_FragColor = mix(gl_Fog.color, lit, f);
}
