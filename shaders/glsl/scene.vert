#version 150

// glint's scene shader: the lecture's lighting with what a scene needs and nothing more.
// PER_FRAGMENT: light in the fragment shader (Phong shading), else per vertex.
// PHONG: the reflection vector, else the halfway vector (Blinn-Phong).
// SPOT: spotlight cones. LIGHTS=N: up to N lights. TEXTURED (per fragment only): diffuse and
// specular maps at the mesh's texture coordinates. The lighting is scene_lighting.glsl's.
// The light's homogeneous w is handled (w = 0 directional), normals go through NormalMatrix
// (the cofactor of ModelView's upper 3x3, computed on the CPU).

#if defined(TEXTURED) && !defined(PER_FRAGMENT)
#error textured scenes light per fragment
#endif

in vec4 vPosition;
in vec3 vNormal;

uniform mat4 ModelView;
uniform mat4 Projection;
uniform mat3 NormalMatrix;

#ifdef PER_FRAGMENT
out vec3 fPosition;
out vec3 fNormal;
#ifdef TEXTURED
in vec2 vTexCoord;
out vec2 fTexCoord;
#endif
#else
out vec4 color;
#include "scene_lighting.glsl"
#endif

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;
    vec3 n = NormalMatrix * vNormal;
#ifdef PER_FRAGMENT
    fPosition = pos;
    fNormal = n;
#ifdef TEXTURED
    fTexCoord = vTexCoord;
#endif
#else
    color = shade(pos, n);
#endif
    gl_Position = Projection * ModelView * vPosition;
}
