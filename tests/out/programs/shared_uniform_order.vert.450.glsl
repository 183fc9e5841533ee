#version 450
layout(location = 0) in vec4 p;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    float a;
    vec3 b;
    mat4 m;
    vec2 onlyFrag;
    vec4 onlyFrag2;
};
void main() { gl_Position = m * p * a + vec4(b, 0.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
