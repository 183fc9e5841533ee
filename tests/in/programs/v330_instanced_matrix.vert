#version 330 core
// LearnOpenGL's instancing chapter: a model matrix per instance as a vertex input (four
// locations, one column each), and a matrix between the stages.
layout (location = 0) in vec3 aPos;
layout (location = 2) in vec2 aTexCoords;
layout (location = 3) in mat4 aInstanceMatrix;
out vec2 TexCoords;
flat out mat3x2 uvTransform;
uniform mat4 projection;
uniform mat4 view;
void main()
{
    TexCoords = aTexCoords;
    uvTransform = mat3x2(aInstanceMatrix[0].xy, aInstanceMatrix[1].xy, aInstanceMatrix[3].xy);
    gl_Position = projection * view * aInstanceMatrix * vec4(aPos, 1.0);
}
