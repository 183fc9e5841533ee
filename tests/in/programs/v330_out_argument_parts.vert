#version 330
// out and inout arguments that are part of a variable: a vector's component, an array's
// element (a constant and a computed index), a struct's member (GLSL 4.60, 6.1.1: copied in at
// the call, back out at the return). naga's front end passed them as pointers it never
// evaluated (an internal error), and WGSL takes no pointer to a vector's component.
in vec4 position;
out vec4 weights;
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
}
