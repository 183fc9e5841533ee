#version 150
in vec4 position;
flat out Ids {
    int instance;
} ids;
void main()
{
    ids.instance = gl_InstanceID;
    gl_Position = position;
}
