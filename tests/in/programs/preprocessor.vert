#version 150
#define NUM_LIGHTS 3
#define SQUARE(x) ((x) * (x))
#define USE_FOG
in vec4 p;
out float fog;
uniform vec4 lightPos[NUM_LIGHTS];
#ifdef USE_SPOT
uniform float spotCutoff;
#endif
#if NUM_LIGHTS > 2 && defined(USE_FOG)
uniform float fogDensity;
#else
uniform float unusedDensity;
#endif
void main() {
    vec4 s = vec4(0.0);
    for (int i = 0; i < NUM_LIGHTS; i++) s += lightPos[i];
    fog = exp(-SQUARE(fogDensity * p.z));
    gl_Position = p + s * 0.0;
}
