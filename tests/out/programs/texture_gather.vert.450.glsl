#version 450
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 modelViewProjection;
    mat4 lightViewProjection;
};
layout(location = 0) in vec3 position;
layout(location = 0) out vec2 uv;
layout(location = 1) out vec4 lightCoord;
void main() {
    uv = position.xy * 0.5 + 0.5;
    lightCoord = lightViewProjection * vec4(position, 1.0);
    gl_Position = modelViewProjection * vec4(position, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
