#version 150
#define FOG_COLOR vec4(0.5, 0.6, 0.7, 1.0)
in float fog;
void main() {
    gl_FragColor = mix(FOG_COLOR, vec4(1.0), fog);
}
