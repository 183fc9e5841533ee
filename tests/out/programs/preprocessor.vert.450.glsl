#version 450
layout(location = 0) in vec4 p;
layout(location = 0) out float fog;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 lightPos[3];
    float fogDensity;
};
void main() {
    vec4 s = vec4(0.0);
    for (int i = 0; i < 3; i++) s += lightPos[i];
    fog = exp(-( (fogDensity * p.z) * (fogDensity * p.z) ));
    gl_Position = p + s * 0.0;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
