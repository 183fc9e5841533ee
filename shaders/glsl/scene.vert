#version 150

// glint's scene shader: the lecture's lighting with what a scene needs and nothing more.
// PER_FRAGMENT: light in the fragment shader (Phong shading), else per vertex.
// PHONG: the reflection vector, else the halfway vector (Blinn-Phong).
// SPOT: a spotlight cone. The light's homogeneous w is handled (w = 0 directional), normals go
// through NormalMatrix (the cofactor of ModelView's upper 3x3, computed on the CPU).

in vec4 vPosition;
in vec3 vNormal;

uniform mat4 ModelView;
uniform mat4 Projection;
uniform mat3 NormalMatrix;
uniform vec4 LightPosition;

#ifdef PER_FRAGMENT
out vec3 fPosition;
out vec3 fNormal;
#else
out vec4 color;
uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform float Shininess;
#ifdef SPOT
uniform vec3 SpotDirection;
uniform float SpotOneMinusCosCutoff; // 2 sin^2(cutoff / 2), from the CPU in f64
uniform float SpotExponent;
#endif
vec3 safe_normalize(vec3 v, vec3 fallback)
{
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(m > 0.0)) return fallback;
    v = v / m;
    return v * inversesqrt(dot(v, v));
}

// The robust model of glint-lighting: light only where n.l > 0, specular only where also
// n.v > 0 and the light is not opposite the viewer, pow of a clamped base, pow(x, 0) = 1.
vec4 shade(vec3 pos, vec3 normal)
{
    vec3 L = safe_normalize(LightPosition.xyz - LightPosition.w * pos, vec3(0.0));
    vec3 E = safe_normalize(-pos, vec3(0.0, 0.0, 1.0));
    vec3 N = safe_normalize(normal, vec3(0.0));
    vec4 c = AmbientProduct;
    float nl = dot(N, L);
    if (nl > 0.0) {
        float att = 1.0;
#ifdef SPOT
        // Inside the cone when 1 - cos(phi) = |(-L) - D|^2 / 2 is at most 1 - cos(cutoff):
        // no cancellation, so a cone of 0.01 degrees stays a cone in f32.
        vec3 D = normalize(SpotDirection);
        vec3 off = -L - D;
        float cos_phi = max(dot(-L, D), 0.0);
        if (0.5 * dot(off, off) <= SpotOneMinusCosCutoff)
            att = SpotExponent == 0.0 ? 1.0 : (cos_phi > 0.0 ? pow(cos_phi, SpotExponent) : 0.0);
        else
            att = 0.0;
#endif
        float s = 0.0;
        float nv = dot(N, E);
#ifdef PHONG
        vec3 R = 2.0 * nl * N - L;
        float base = clamp(dot(E, R), 0.0, 1.0);
        if (nv > 0.0) s = Shininess == 0.0 ? 1.0 : (base > 0.0 ? pow(base, Shininess) : 0.0);
#else
        vec3 h = L + E;
        if (nv > 0.0 && dot(h, h) > 1e-12) {
            float base = clamp(dot(N, normalize(h)), 0.0, 1.0);
            s = Shininess == 0.0 ? 1.0 : (base > 0.0 ? pow(base, Shininess) : 0.0);
        }
#endif
        c += att * (nl * DiffuseProduct + s * SpecularProduct);
    }
    return vec4(c.rgb, 1.0);
}
#endif

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;
    vec3 n = NormalMatrix * vNormal;
#ifdef PER_FRAGMENT
    fPosition = pos;
    fNormal = n;
#else
    color = shade(pos, n);
#endif
    gl_Position = Projection * ModelView * vPosition;
}
