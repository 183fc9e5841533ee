#version 330 core
in vec2 TexCoords;
flat in mat3x2 uvTransform;
out vec4 FragColor;
void main()
{
    FragColor = vec4(uvTransform * vec3(TexCoords, 1.0), 0.0, 1.0);
}
