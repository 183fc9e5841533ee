#version 330
// Built-ins naga cannot take, which glint defines itself: outerProduct, matrixCompMult, isnan,
// isinf (each overload a program is likely to call).
in vec4 p;
in vec3 n;
out vec4 tint;
uniform mat4 mvp;
void main() {
    mat3 nn = outerProduct(n, n);
    mat4 scale = matrixCompMult(mvp, mat4(2.0));
    mat2x3 side = outerProduct(n, p.xy);
    tint = vec4(nn[0] + side[1], 1.0);
    if (any(isnan(p)) || isinf(p.w))
        tint = vec4(1.0, 0.0, 1.0, 1.0);
    gl_Position = scale * p;
}
