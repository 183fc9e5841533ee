#version 330
// Texture lookups under control flow WGSL cannot prove uniform: a parallax-mapping loop that
// samples until it leaves the surface, a lookup after discard, derivatives in a branch.
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aUV;
out vec2 uv;
out vec3 viewDir;
uniform mat4 mvp;
uniform vec3 eye;
void main() {
    uv = aUV;
    viewDir = normalize(eye - aPos);
    gl_Position = mvp * vec4(aPos, 1.0);
}
