#version 400 core
// textureGather in GL 4.00 (GLSL 4.00, 8.9.4), with loose sampler uniforms: a 2x2
// percentage-closer filter on a shadow map (a reference depth), the alpha of four texels (a
// component), and a cube map's green; GLSL ES 3.00 and GLSL 3.30 lack it (E1300).
uniform sampler2DShadow shadowMap;
uniform sampler2D albedo;
uniform samplerCube environment;
in vec2 uv;
in vec4 lightCoord;
out vec4 color;
void main() {
    vec3 p = lightCoord.xyz / lightCoord.w * 0.5 + 0.5;
    float lit = dot(textureGather(shadowMap, p.xy, p.z), vec4(0.25));
    float coverage = dot(textureGather(albedo, uv, 3), vec4(0.25));
    vec4 green = textureGather(environment, vec3(uv * 2.0 - 1.0, 1.0), 1);
    color = vec4(texture(albedo, uv).rgb * lit + green.xyz * 0.1, coverage);
}
