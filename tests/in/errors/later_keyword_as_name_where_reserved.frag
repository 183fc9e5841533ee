#version 400 core
// From GLSL 400 on, patch is a keyword (GLSL 330 leaves it to users, and glint renames it).
out vec4 c;
void main() {
    float patch = 1.0;
    c = vec4(patch);
}
