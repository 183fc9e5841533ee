#version 330 core
in VS_IN {
    vec3 aPos;
} vin;
void main()
{
    gl_Position = vec4(vin.aPos, 1.0);
}
