#version 460
layout(std430, binding = 0) readonly buffer Objects { mat4 models[]; } objects;
layout(location = 0) in vec3 position;
void main() {
    gl_Position = objects.models[gl_BaseInstance] * vec4(position, 1.0);
}
