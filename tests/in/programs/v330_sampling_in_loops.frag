#version 330
in vec2 uv;
in vec3 viewDir;
out vec4 color;
uniform sampler2D depthMap;
uniform sampler2D diffuseMap;
uniform float heightScale;
int layers = 16;
void main() {
    float layerDepth = 1.0 / float(layers);
    float current = 0.0;
    vec2 delta = viewDir.xy / viewDir.z * heightScale / float(layers);
    vec2 coords = uv;
    float depth = texture(depthMap, coords).r;
    while (current < depth) {
        coords -= delta;
        depth = texture(depthMap, coords).r;
        current += layerDepth;
    }
    if (coords.x > 1.0 || coords.y > 1.0 || coords.x < 0.0 || coords.y < 0.0)
        discard;
    vec4 c = texture(diffuseMap, coords);
    if (c.a > 0.5)
        c.rgb *= 1.0 + fwidth(coords.x);
    color = c;
}
