#version 150
// An output block without an instance name (its members are used by name) and one with;
// interpolation qualifiers on members.
in vec4 position;
in vec3 color;
uniform mat4 mvp;

out Shading {
    noperspective vec3 tint;
    float depth;
};

out Ids {
    flat int instance;
} ids;

void main()
{
    tint = color;
    depth = position.z;
    ids.instance = gl_InstanceID;
    gl_Position = mvp * position;
}
