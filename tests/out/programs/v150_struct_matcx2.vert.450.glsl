#version 450
struct Light { mat2x3 rot; vec3 dir; float w[2]; mat3 skew; mat2x3 pair[2]; bool on; };
struct Xform { mat2x3 m; vec2 t; mat4x3 big; };
struct glint_std140_Light {
    vec4 rot[2];
    vec3 dir;
    vec4 w[2];
    vec4 skew[3];
    vec4 pair[4];
    uint on;
};
Light glint_load_Light(glint_std140_Light v) {
    Light r;
    r.rot = mat2x3(mat2(v.rot[0].xy, v.rot[1].xy));
    r.dir = v.dir;
    r.w[0] = v.w[0].x;
    r.w[1] = v.w[1].x;
    r.skew = mat3(mat3x2(v.skew[0].xy, v.skew[1].xy, v.skew[2].xy));
    r.pair[0] = mat2x3(mat2(v.pair[2 * (0) + 0].xy, v.pair[2 * (0) + 1].xy));
    r.pair[1] = mat2x3(mat2(v.pair[2 * (1) + 0].xy, v.pair[2 * (1) + 1].xy));
    r.on = (v.on != 0u);
    return r;
}
struct glint_std140_Xform {
    vec4 m[2];
    vec2 t;
    vec4 big[4];
};
Xform glint_load_Xform(glint_std140_Xform v) {
    Xform r;
    r.m = mat2x3(mat2(v.m[0].xy, v.m[1].xy));
    r.t = v.t;
    r.big = mat4x3(mat4x2(v.big[0].xy, v.big[1].xy, v.big[2].xy, v.big[3].xy));
    return r;
}
layout(std140, set = 0, binding = 0) uniform Uniforms {
    glint_std140_Light lights[2];
    glint_std140_Xform xf;
    vec4 R[2];
};
Light glint_at_lights(int i) {
    return glint_load_Light(lights[i]);
}
layout(location = 0) in vec4 vPosition;
layout(location = 0) out vec2 uv;
Light tweak(Light l)
{
    l.rot =mat2x3(mat2( l.rot) * mat2(2.0));
    l.rot[1] =vec3(vec2( vec2(0.5, 1.5)), 0.0);
    l.rot[0][1] += 3.0;
    l.pair[1] =mat2x3(mat2( l.rot));
    l.pair[0][1][0] = 2.0;
    return l;
}

void main() {
    Light a = glint_at_lights(int(1));
    Light b = a;
    b.on = true;
    Xform x = Xform(mat2x3(mat2((glint_load_Xform(xf)).m) * mat2(3.0)), vec2(1.0),mat4x3( mat4x2(1.0)));
    x.t += x.m[1].xy + (mat4x2(x.big) * vec4(1.0));
    Light c = tweak(a);
    vec2 p =mat2( a.rot) * (mat2(R[0].xy, R[1].xy)) * vPosition.xy + glint_at_lights(int(0)).rot[1].xy +mat3x2( c.skew) * vec3(1.0) + glint_at_lights(int(1)).pair[1][0].xy;
    if (glint_at_lights(int(0)).on && b.on) p *= glint_at_lights(int(0)).w[1] + glint_at_lights(int(1)).rot[1][0];
    uv = (mat2(c.rot) * p + b.rot[0].xy) * c.pair[1][1].y;
    gl_Position = vec4(p, glint_at_lights(int(1)).dir.z, 1.0);
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
