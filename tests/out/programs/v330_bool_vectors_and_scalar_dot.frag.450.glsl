#version 450
layout(std140, set = 0, binding = 0) uniform Uniforms {
    uint highlighted;
    uvec2 mask;
    float threshold;
};
layout(location = 0) in float height;
layout(location = 0) out vec4 color;
float weight(float h) {
    return((h) * ( 0.5)) + ((h + 1.0) * ( h));
}

void main() {
    bool above = height > threshold;
    vec3 tint = vec3(float(((highlighted != 0u)))) * 0.5 + vec3(float(above)) * 0.25;
    ivec2 steps = ivec2(int(height < 0.0 || ((highlighted != 0u))));
    vec4 lit = vec4(float( !(height < threshold)));
    vec2 masked = vec2((notEqual(mask, uvec2(0u))));
    float d = ((height) * ( height)) + ((threshold) * ( 2.0));
    color = vec4(tint, 1.0) * lit + vec4(masked, float(steps.x), d * weight(height));
}
