#version 450
// GLSL 4.60, 4.4.1: where both stages give a location, the location matches an output to an
// input, whatever their names. A block's binding stays as written (sets other than 0:
// tests/in/modern).
layout(set = 0, binding = 3) uniform Frame { mat4 viewProjection; } frame;
layout(set = 0, binding = 1) uniform Object { mat4 model; vec4 tint; } object;
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec2 inUV;
layout(location = 0) out vec2 outUV;
layout(location = 1) out vec4 outTint;
void main() {
    outUV = inUV;
    outTint = object.tint;
    gl_Position = frame.viewProjection * object.model * vec4(inPosition, 1.0);
}
