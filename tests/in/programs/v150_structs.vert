#version 150
struct Material { vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };
struct Light { vec4 position; vec3 color; bool enabled; float falloff[2]; };
struct Scene { Light key; vec2 skew[2]; };
in vec4 p;
in vec3 n;
out vec4 c;
uniform Material material;
uniform Light lights[2];
uniform Scene scene;
void main() {
    vec4 sum = material.ambient;
    for (int i = 0; i < 2; i++) {
        if (lights[i].enabled)
            sum += material.diffuse * vec4(lights[i].color, 1.0) * max(dot(n, lights[i].position.xyz), 0.0) * lights[i].falloff[1];
    }
    Light k = scene.key;
    c = sum + k.position * material.shininess + vec4(scene.skew[0], scene.skew[1]);
    gl_Position = p;
}
