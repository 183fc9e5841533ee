#version 150

// Every std140 case that trips a hand-written layout, for the layout tests.

struct Inner { vec2 uv; float w; };
struct Outer { vec3 p; Inner inner; float tail; };
struct Lone { float s; };

in vec4 vPosition;

uniform vec3 a3;        // vec3 then float: the float packs at +12
uniform float afterA3;
uniform vec3 b3;        // vec3 then vec3: the next starts at +16
uniform vec3 c3;
uniform float w4[4];    // 16-byte stride
uniform vec2 uv3[3];    // 16-byte stride
uniform mat2 m2;        // two 16-byte columns
uniform mat3 m3;        // three 16-byte columns
uniform mat3x2 m32;     // three 16-byte columns of 2
uniform Inner one;
uniform Inner two[2];
uniform bool flag;
uniform ivec2 iv2;
uniform uint u1;
uniform Outer nested;
uniform float beforeLone;
uniform Lone lone;      // a struct of one float: aligned to 16 and 16 bytes long
uniform float afterLone;
uniform Lone lones[2];  // stride 16

void main()
{
    float s = afterA3 + a3.x + b3.y + c3.z + w4[1] + uv3[2].y + m2[1].x + m3[2].z + m32[2].y;
    s += one.w + two[1].uv.x + (flag ? 1.0 : 0.0) + float(iv2.y) + float(u1);
    s += nested.p.x + nested.inner.w + nested.tail;
    s += beforeLone + lone.s + afterLone + lones[1].s;
    gl_Position = vPosition * s;
}
