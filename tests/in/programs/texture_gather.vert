#version 400 core
// A vertex stage for texture_gather.frag: a shadow-map coordinate beside the position.
uniform mat4 modelViewProjection;
uniform mat4 lightViewProjection;
in vec3 position;
out vec2 uv;
out vec4 lightCoord;
void main() {
    uv = position.xy * 0.5 + 0.5;
    lightCoord = lightViewProjection * vec4(position, 1.0);
    gl_Position = modelViewProjection * vec4(position, 1.0);
}
