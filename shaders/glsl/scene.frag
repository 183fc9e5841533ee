#version 150

// glint's scene shader, fragment stage: see scene.vert.

#ifdef PER_FRAGMENT
in vec3 fPosition;
in vec3 fNormal;
#ifdef TEXTURED
in vec2 fTexCoord;
uniform sampler2D DiffuseMap;
uniform sampler2D SpecularMap;
#endif
#include "scene_lighting.glsl"
#else
in vec4 color;
#endif

void main()
{
#if defined(PER_FRAGMENT) && defined(TEXTURED)
    gl_FragColor = shade(fPosition, fNormal, texture(DiffuseMap, fTexCoord), texture(SpecularMap, fTexCoord));
#elif defined(PER_FRAGMENT)
    gl_FragColor = shade(fPosition, fNormal);
#else
    gl_FragColor = color;
#endif
}
