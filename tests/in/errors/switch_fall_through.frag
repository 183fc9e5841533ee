#version 130
uniform int mode;
out vec4 c;
void main() {
    vec3 v = vec3(0.0);
    switch (mode) {
    case 0:
        v.x = float(mode) + 1.0;
    case 1:
        v.y = 2.0;
        if (v.x > 5.0) break;
    case 2:
        v.z += 3.0;
        break;
    default:
        v = vec3(9.0);
    }
    c = vec4(v, 1.0);
}
