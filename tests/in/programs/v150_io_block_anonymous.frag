#version 150
in Shading {
    noperspective vec3 tint;
    float depth;
};

in Ids {
    flat int instance;
} ids;

out vec4 outColor;

void main()
{
    vec3 c = tint;
    {
        // A local that shadows the member: left as the user's.
        float depth = 0.5;
        c *= depth;
    }
    outColor = vec4(c * depth, float(ids.instance));
}
