#version 450
layout(location = 0) out vec4 fragColor;
layout(location = 0) in vec2 uv;
layout(set = 0, binding = 2) uniform textureCube env;
layout(set = 0, binding = 3) uniform sampler env_sampler;
layout(set = 0, binding = 0) uniform texture2D displacement;
layout(set = 0, binding = 1) uniform sampler displacement_sampler;
void main() {
    fragColor = texture(samplerCube(env, env_sampler), vec3(uv, 1.0)) + texture(sampler2D(displacement, displacement_sampler), uv);
}
