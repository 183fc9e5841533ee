#version 330
in vec4 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
out vec3 fN;
out vec3 fPos;
out vec2 fUV;
uniform mat4 ModelView;
uniform mat4 Projection;
void main() {
    fN = mat3(ModelView) * vNormal;
    fPos = (ModelView * vPosition).xyz;
    fUV = vTexCoord;
    gl_Position = Projection * ModelView * vPosition;
}
