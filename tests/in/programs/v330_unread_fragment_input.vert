#version 330
// GLSL 4.60, 4.3.4: a fragment input no vertex output feeds is a link error only where the
// fragment shader uses it; glint drops one it never reads (warning W0402).
in vec3 position;
out vec3 normal;
void main() {
    normal = position;
    gl_Position = vec4(position, 1.0);
}
