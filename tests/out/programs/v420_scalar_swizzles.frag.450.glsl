#version 450
layout(location = 0) in vec4 spread;
layout(location = 0) out vec4 color;
void main() {
    float a = spread.a;
    color = vec4(spread.rgb *vec3( a) , a);
}
