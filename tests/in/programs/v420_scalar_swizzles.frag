#version 420
// Swizzles of scalar expressions: a call's result, a parenthesized sum, a vector's call (which
// keeps its meaning), and int and bool results.
in vec4 spread;
out vec4 color;
uniform float ambient;
void main() {
    float a = spread.a;
    vec3 n = normalize(spread.xyz);
    vec3 diffuse = max(dot(n, vec3(0.0, 0.0, 1.0)), ambient).rrr;
    vec2 both = (a + ambient).xx;
    vec3 firsts = normalize(spread).xxx;
    ivec2 i = int(a * 4.0).xx;
    bvec3 b = (a > 0.5).xxx;
    color = vec4(spread.rgb * a.rrr + diffuse + firsts, a.r) + vec4(both, vec2(i)) + vec4(b, 1.0);
}
