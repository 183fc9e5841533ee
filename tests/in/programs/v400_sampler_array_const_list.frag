#version 400 core
// A sampler array sized by the second constant of a list, indexed by the first: both
// declarators of `const int` count (glslang accepts it).
const int BASE = 1, LAYERS = BASE + 2;
in vec2 vUv;
in vec3 vWorld;
uniform sampler2D uLayers[LAYERS];
out vec4 fragColor;

void main() {
    vec4 a = texture(uLayers[BASE], vUv);
    vec4 b = texture(uLayers[LAYERS - 1], vUv * 2.0);
    fragColor = mix(a, b, clamp(vWorld.z, 0.0, 1.0));
}
