#version 330
// Point-sprite code writes gl_PointSize, which WGSL lacks: glint keeps the writes in a
// private variable and says so (W0303).
in vec4 p;
uniform float size;
out vec4 c;
void main() {
    gl_PointSize = size * 2.0;
    c = vec4(gl_PointSize / 64.0);
    gl_Position = p;
}
