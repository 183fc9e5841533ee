// glint's scene lighting, included by scene.vert (the per-vertex variants) and scene.frag (the
// per-fragment ones): glint-lighting's robust model, summed over the scene's lights.
//
// LIGHTS=N: an array of N lights, LightCount of them lit; else one light.
// SPOT: every light has a cone (in an array, a light without one gets
//   SpotOneMinusCosCutoff = 4, more than any 1 - cos: a cone holding every direction, and
//   SpotExponent = 0).
// TEXTURED: the ambient and diffuse products are multiplied by the diffuse map's colour, the
//   specular product by the specular map's (LearnOpenGL's lighting maps); shade() takes them.

#ifdef LIGHTS
uniform int LightCount;
uniform vec4 LightPosition[LIGHTS];
uniform vec4 AmbientProduct[LIGHTS], DiffuseProduct[LIGHTS], SpecularProduct[LIGHTS];
#define LIGHT(name) name[i]
#else
uniform vec4 LightPosition;
uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
#define LIGHT(name) name
#endif
uniform float Shininess;
#ifdef SPOT
#ifdef LIGHTS
uniform vec3 SpotDirection[LIGHTS];
uniform float SpotOneMinusCosCutoff[LIGHTS]; // 2 sin^2(cutoff / 2), from the CPU in f64
uniform float SpotExponent[LIGHTS];
#else
uniform vec3 SpotDirection;
uniform float SpotOneMinusCosCutoff; // 2 sin^2(cutoff / 2), from the CPU in f64
uniform float SpotExponent;
#endif
#endif

#ifdef TEXTURED
#define MAPS , vec4 kd, vec4 ks
#define MAPS_ARGS , kd, ks
#define DIFFUSE_MAP * kd
#define SPECULAR_MAP * ks
#else
#define MAPS
#define MAPS_ARGS
#define DIFFUSE_MAP
#define SPECULAR_MAP
#endif

vec3 safe_normalize(vec3 v, vec3 fallback)
{
    float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
    if (!(m > 0.0)) return fallback;
    v = v / m;
    return v * inversesqrt(dot(v, v));
}

// One light's term: light only where n.l > 0, specular only where also n.v > 0 and the light
// is not opposite the viewer, pow of a clamped base, pow(x, 0) = 1. `i` names the light in an
// array (unused with one light).
vec4 light_term(int i, vec3 pos, vec3 N, vec3 E MAPS)
{
    vec3 L = safe_normalize(LIGHT(LightPosition).xyz - LIGHT(LightPosition).w * pos, vec3(0.0));
    vec4 c = LIGHT(AmbientProduct) DIFFUSE_MAP;
    float nl = dot(N, L);
    if (nl > 0.0) {
        float att = 1.0;
#ifdef SPOT
        // Inside the cone when 1 - cos(phi) = |(-L) - D|^2 / 2 is at most 1 - cos(cutoff):
        // no cancellation, so a cone of 0.01 degrees stays a cone in f32.
        vec3 D = normalize(LIGHT(SpotDirection));
        vec3 off = -L - D;
        float cos_phi = max(dot(-L, D), 0.0);
        float e = LIGHT(SpotExponent);
        if (0.5 * dot(off, off) <= LIGHT(SpotOneMinusCosCutoff))
            att = e == 0.0 ? 1.0 : (cos_phi > 0.0 ? pow(cos_phi, e) : 0.0);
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
        c += att * (nl * LIGHT(DiffuseProduct) DIFFUSE_MAP + s * LIGHT(SpecularProduct) SPECULAR_MAP);
    }
    return c;
}

vec4 shade(vec3 pos, vec3 normal MAPS)
{
    vec3 E = safe_normalize(-pos, vec3(0.0, 0.0, 1.0));
    vec3 N = safe_normalize(normal, vec3(0.0));
#ifdef LIGHTS
    vec4 c = vec4(0.0);
    for (int i = 0; i < LightCount; ++i)
        c += light_term(i, pos, N, E MAPS_ARGS);
#else
    vec4 c = light_term(0, pos, N, E MAPS_ARGS);
#endif
    return vec4(c.rgb, 1.0);
}
