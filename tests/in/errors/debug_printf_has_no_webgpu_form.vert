#version 450
#extension GL_EXT_debug_printf : enable
// WebGPU's shaders cannot print: E0345 at the extension (its string was an unexpected
// character before).
layout(location = 0) in vec3 position;
void main() {
    debugPrintfEXT("position %v3f", position);
    gl_Position = vec4(position, 1.0);
}
