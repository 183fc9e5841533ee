#version 120
varying vec2 texel;
varying vec3 shadowCoord;
void main() {
    texel = gl_MultiTexCoord0.xy;
    shadowCoord = gl_Vertex.xyz * 0.5 + 0.5;
    gl_Position = ftransform();
}
