#version 120
varying vec2 v_uv;
uniform sampler2D diffuseMap;
uniform vec3 lightColor;
void main() {
    vec4 c = texture2D(diffuseMap, v_uv);
    vec4 p = texture2DProj(diffuseMap, vec3(v_uv, 1.0));
    gl_FragColor = vec4(c.rgb * lightColor, c.a) + 0.0 * p;
}
