#version 120
varying vec3 n;
uniform vec4 albedo;
void main() {
    gl_FragData[0] = albedo;
    gl_FragData[1] = vec4(normalize(n) * 0.5 + 0.5, 1.0);
}
