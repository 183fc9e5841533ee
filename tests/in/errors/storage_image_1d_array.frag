#version 450
layout(rgba8, binding = 0) uniform readonly image1DArray strip;
layout(location = 0) out vec4 color;
void main() {
    color = imageLoad(strip, ivec2(0, 0));
}
