#version 150
out vec4 o;
uniform float weights[4];
void main() {
    float[4] all = weights;
    o = vec4(all[0], all[1], weights[2], weights[3]);
}
