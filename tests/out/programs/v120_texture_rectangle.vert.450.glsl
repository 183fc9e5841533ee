#version 450
layout(location = 0) in vec4 glint_gl_Vertex;
layout(location = 1) in vec4 glint_gl_MultiTexCoord0;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 glint_gl_ModelViewProjectionMatrix;
};
layout(location = 0) out vec2 texel;
layout(location = 1) out vec3 shadowCoord;
void main() {
    texel = glint_gl_MultiTexCoord0.xy;
    shadowCoord = glint_gl_Vertex.xyz * 0.5 + 0.5;
    gl_Position = ( glint_gl_ModelViewProjectionMatrix * glint_gl_Vertex ) ;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
