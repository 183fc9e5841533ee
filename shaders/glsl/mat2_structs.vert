#version 150

// Structs with matCx2 members, which naga lays out in no struct: glint declares them matCx3
// (the same std140 bytes) and converts every use. For the layout and GPU tests.

struct Frame2 { mat2 rot; vec2 t; mat3x2 skew; mat2 pair[2]; };
struct Pair2 { mat2 a; float s; mat4x2 b; };

in vec4 vPosition;

uniform Frame2 frames[2];
uniform Pair2 pair;
uniform mat2 loose;

Frame2 moved(Frame2 f, vec2 by)
{
    f.t += by;
    f.rot[1] = f.rot[1] + by;
    return f;
}

void main()
{
    Frame2 f = moved(frames[1], vec2(0.5));
    Pair2 p = Pair2(pair.a * loose, pair.s, pair.b);
    vec2 q = f.rot * vPosition.xy + f.t + f.skew * vPosition.xyz + f.pair[1][0];
    q += p.a * q + p.b * vPosition + frames[0].rot[1];
    gl_Position = vec4(q, 0.0, 1.0);
}
