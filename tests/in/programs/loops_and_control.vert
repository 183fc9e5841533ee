#version 130
in vec3 position;
out float height;
uniform int octaves;
uniform float persistence;
float noise(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
void main() {
    float h = 0.0;
    float amp = 1.0;
    int i = 0;
    while (i < octaves) {
        h += noise(position.xz * float(i)) * amp;
        amp *= persistence;
        if (amp < 0.01) break;
        i++;
    }
    height = h;
    gl_Position = vec4(position.x, h, position.z, 1.0);
}
