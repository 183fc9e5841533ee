#version 330
uniform Object { mat4 model; vec4 tint; } object;
in vec4 vTint;
out vec4 frag;
uniform float time;
void main() {
    frag = vTint + object.tint * sin(time);
}
