#version 150

// Per-fragment lighting (Phong shading): the vertex shader passes the eye-space
// normal, the view vector and the light vector; the fragment shader lights.

in vec4 vPosition;
in vec3 vNormal;
out vec3 fN;
out vec3 fE;
out vec3 fL;

uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec4 LightPosition;

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;
    fN = (ModelView * vec4(vNormal, 0.0)).xyz;
    fE = -pos;
    fL = LightPosition.xyz - pos;

    gl_Position = Projection * ModelView * vPosition;
}
