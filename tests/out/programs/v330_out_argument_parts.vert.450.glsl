#version 450
layout(location = 0) in vec4 position;
layout(location = 0) out vec4 weights;
struct Pair { float first; vec2 second; };
void bump(inout float x, float by) { x += by; }
void fill(out vec2 v) { v = vec2(0.25, 0.75); }
void twice(inout float a, out float b) { b = a * 2.0; a = a + 1.0; }
void main() {
    vec4 w = vec4(0.0);
    float a[3] = float[3](1.0, 2.0, 3.0);
    Pair p = Pair(0.5, vec2(0.0));
    bump(w.y, position.x);
    bump(a[1], 0.5);
    for (int i = 0; i < 3; i++) {
        if (position.y > 0.0)
            bump(a[i], float(i));
    }
    fill(p.second);
    twice(w.x, w.z);
    twice(p.first, a[2]);
    weights = w + vec4(a[0], a[1], a[2], p.first) + vec4(p.second, 0.0, 0.0);
    gl_Position = position;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
