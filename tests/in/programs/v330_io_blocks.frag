#version 330 core
// The matching input block under another instance name; a local named like a member.
in VS_OUT {
    vec3 normal;
    flat int id;
    vec2 uv[2];
} fs_in;

uniform vec3 lightDir;
out vec4 FragColor;

void main()
{
    vec3 normal = normalize(fs_in.normal);
    float d = max(dot(normal, -lightDir), 0.0);
    FragColor = vec4(vec3(d) + vec3(fs_in.uv[1], 0.0), float(fs_in.id & 1));
}
