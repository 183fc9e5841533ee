#version 330 core
// A vertex stage for v330_bool_vectors_and_scalar_dot.frag.
layout(location = 0) in vec3 position;
out float height;
void main() {
    height = position.y;
    gl_Position = vec4(position, 1.0);
}
