#version 450
layout(location = 0) in vec3 position;
layout(location = 0) out float height;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    int octaves;
    float persistence;
    vec4 low;
    vec4 high;
};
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
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
