#version 330
// A point sprite's fragment shader reads gl_PointCoord: WebGPU draws every point one pixel
// wide, whose one fragment is at the point's centre, (0.5, 0.5) (W0310).
in vec4 c;
out vec4 o;
void main() { o = c * vec4(gl_PointCoord, 0.0, 1.0); }
