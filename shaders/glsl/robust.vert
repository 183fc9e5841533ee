#version 150

// Per-vertex Blinn-Phong for the hard cases: the light's homogeneous w handled
// (w = 0 directional, w = 1 point), normals by a normal matrix (the cofactor of
// ModelView's upper 3x3, computed on the CPU), safe normalization, specular only
// where n.l > 0 and n.v > 0, and pow of a clamped base.

in vec4 vPosition;
in vec3 vNormal;
out vec4 color;

uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat3 NormalMatrix;
uniform mat4 Projection;
uniform vec4 LightPosition;
uniform float Shininess;

vec3 safe_normalize(vec3 v, vec3 fallback)
{
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(m > 0.0)) return fallback;
    v = v / m;
    return v * inversesqrt(dot(v, v));
}

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;

    vec3 L = safe_normalize( LightPosition.xyz - LightPosition.w * pos, vec3(0.0) );
    vec3 E = safe_normalize( -pos, vec3(0.0, 0.0, 1.0) );
    vec3 N = safe_normalize( NormalMatrix * vNormal, vec3(0.0) );

    float nl = dot(N, L);
    float nv = dot(N, E);
    vec4 c = AmbientProduct;
    if (nl > 0.0) {
        c += nl * DiffuseProduct;
        vec3 h = L + E;
        if (nv > 0.0 && dot(h, h) > 1e-12) {
            float nh = clamp(dot(N, normalize(h)), 0.0, 1.0);
            float s = Shininess == 0.0 ? 1.0 : (nh > 0.0 ? pow(nh, Shininess) : 0.0);
            c += s * SpecularProduct;
        }
    }

    gl_Position = Projection * ModelView * vPosition;
    color = vec4(c.rgb, 1.0);
}
