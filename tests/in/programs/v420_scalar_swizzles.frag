#version 420
in vec4 spread;
out vec4 color;
void main() {
    float a = spread.a;
    color = vec4(spread.rgb * a.rrr, a.r);
}
