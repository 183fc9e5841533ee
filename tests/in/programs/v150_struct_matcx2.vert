#version 150
// Structs with matCx2 members (naga lays out matCx2 in no struct: glint declares them matCx3,
// the same std140 bytes, and converts each use): uniform arrays of them, local copies written
// whole, by column and by component, constructors, parameters and return values.
struct Light { mat2 rot; vec3 dir; float w[2]; mat3x2 skew; mat2 pair[2]; bool on; };
struct Xform { mat2 m; vec2 t; mat4x2 big; };
uniform Light lights[2];
uniform Xform xf;
uniform mat2 R;
in vec4 vPosition;
out vec2 uv;

Light tweak(Light l)
{
    l.rot = l.rot * mat2(2.0);
    l.rot[1] = vec2(0.5, 1.5);
    l.rot[0][1] += 3.0;
    l.pair[1] = l.rot;
    l.pair[0][1].x = 2.0;
    return l;
}

void main() {
    Light a = lights[1];
    Light b = a;
    b.on = true;
    Xform x = Xform(xf.m * mat2(3.0), vec2(1.0), mat4x2(1.0));
    x.t += x.m[1] + (x.big * vec4(1.0));
    Light c = tweak(a);
    vec2 p = a.rot * R * vPosition.xy + lights[0].rot[1] + c.skew * vec3(1.0) + lights[1].pair[1][0];
    if (lights[0].on && b.on) p *= lights[0].w[1] + lights[1].rot[1][0];
    uv = (c.rot * p + b.rot[0]) * c.pair[1][1].y;
    gl_Position = vec4(p, lights[1].dir.z, 1.0);
}
