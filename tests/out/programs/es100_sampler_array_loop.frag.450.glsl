#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec2 vUv;
layout(set = 0, binding = 1) uniform texture2D uLayer__0;
layout(set = 0, binding = 2) uniform sampler uLayer__0_sampler;
layout(set = 0, binding = 3) uniform texture2D uLayer__1;
layout(set = 0, binding = 4) uniform sampler uLayer__1_sampler;
layout(set = 0, binding = 5) uniform texture2D uLayer__2;
layout(set = 0, binding = 6) uniform sampler uLayer__2_sampler;
layout(set = 0, binding = 7) uniform texture2D uLayer__3;
layout(set = 0, binding = 8) uniform sampler uLayer__3_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec4 uWeight[4];
};
float glint_at_uWeight(int i) {
    return uWeight[i].x;
}
void main() {
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 4; i++) {
        sum += ( int (i ) == 0 ? texture( sampler2D(uLayer__0, uLayer__0_sampler), vUv) : int (i ) == 1 ? texture( sampler2D(uLayer__1, uLayer__1_sampler), vUv) : int (i ) == 2 ? texture( sampler2D(uLayer__2, uLayer__2_sampler), vUv) : texture( sampler2D(uLayer__3, uLayer__3_sampler), vUv) ) * glint_at_uWeight(int(i));
    }
    fragColor = sum;
}
