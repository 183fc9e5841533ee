#version 450
layout(location = 0) in vec4 p;
struct Fog {
    vec3 color;
    float density;
};
layout(std140, set = 0, binding = 0) uniform Uniforms {
    Fog fog;
};
layout(location = 0) out vec4 c;
void main() {
    Fog f = fog;
    c = vec4(f.color, fog.density);
    gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
