#version 420
// Swizzles of scalars (GLSL 4.20, 5.5: a scalar takes .x, .r and .s, repeated up to four
// times): of a local, a parameter, a global and a loop variable, int, uint and bool too, and a
// vector of the same name in an inner scope keeps its own swizzle.
in vec4 position;
out vec4 spread;
const float gain = 2.0;
vec3 grey(float v) { return v.rrr; }
void main() {
    float k = position.x, w = position.w;
    int n = 3;
    uint u = 2u;
    bool on = position.y > 0.0;
    vec4 s = vec4(k.x, w.ss, k) + gain.xxxx;
    {
        vec3 k = position.xyz;
        s.xyz += k.xxx;
    }
    for (float t = 0.0; t < 2.0; t += 1.0) {
        s.xy += t.rr;
    }
    ivec2 ni = n.xx;
    uvec3 ui = u.sss;
    bvec2 b = on.xx;
    spread = s + vec4(grey(k), float(ni.y)) + vec4(ui, 0.0) + vec4(b, b);
    gl_Position = position;
}
