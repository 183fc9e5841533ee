#version 450
struct Material { vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };
struct Light { vec4 position; vec3 color; bool enabled; float falloff[2]; };
struct Scene { Light key; vec2 skew[2]; };
layout(location = 0) in vec4 p;
layout(location = 1) in vec3 n;
layout(location = 0) out vec4 c;
struct glint_std140_Light {
    vec4 position;
    vec3 color;
    uint enabled;
    vec4 falloff[2];
};
Light glint_load_Light(glint_std140_Light v) {
    Light r;
    r.position = v.position;
    r.color = v.color;
    r.enabled = (v.enabled != 0u);
    r.falloff[0] = v.falloff[0].x;
    r.falloff[1] = v.falloff[1].x;
    return r;
}
struct glint_std140_Scene {
    glint_std140_Light key;
    vec4 skew[2];
};
Scene glint_load_Scene(glint_std140_Scene v) {
    Scene r;
    r.key = glint_load_Light(v.key);
    r.skew[0] = v.skew[0].xy;
    r.skew[1] = v.skew[1].xy;
    return r;
}
layout(std140, set = 0, binding = 0) uniform Uniforms {
    Material material;
    glint_std140_Light lights[2];
    glint_std140_Scene scene;
};
Light glint_at_lights(int i) {
    return glint_load_Light(lights[i]);
}
void main() {
    vec4 sum = material.ambient;
    for (int i = 0; i < 2; i++) {
        if (glint_at_lights(int(i)).enabled)
            sum += material.diffuse * vec4(glint_at_lights(int(i)).color, 1.0) * max(dot(n, glint_at_lights(int(i)).position.xyz), 0.0) * glint_at_lights(int(i)).falloff[1];
    }
    Light k = (glint_load_Scene(scene)).key;
    c = sum + k.position * material.shininess + vec4((glint_load_Scene(scene)).skew[0], (glint_load_Scene(scene)).skew[1]);
    gl_Position = p;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
