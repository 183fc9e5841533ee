#version 450
vec2 glint_rect_coord(vec2 p, vec2 size) { return p / size; }
vec3 glint_rect_coord(vec3 p, vec2 size) { return vec3(p.xy / size, p.z); }
vec4 glint_rect_coord(vec4 p, vec2 size) { return vec4(p.xy / size, p.zw); }
vec3 glint_1d_shadow_coord(vec3 p) { return vec3(p.x, 0.5, p.z); }
vec4 glint_1d_shadow_coord(vec4 p) { return vec4(p.x, 0.5 * p.w, p.z, p.w); }
layout(location = 0) out vec4 fragColor;
layout(set = 0, binding = 1) uniform texture2D frame;
layout(set = 0, binding = 2) uniform sampler frame_sampler;
layout(set = 0, binding = 3) uniform texture2D depthRect;
layout(set = 0, binding = 4) uniform samplerShadow depthRect_sampler;
layout(set = 0, binding = 5) uniform texture2D ramp;
layout(set = 0, binding = 6) uniform samplerShadow ramp_sampler;
layout(location = 0) in vec2 texel;
layout(location = 1) in vec3 shadowCoord;
void main() {
    vec4 c = texture(sampler2D(frame, frame_sampler),glint_rect_coord( texel,vec2(textureSize(sampler2D(frame, frame_sampler) ,0) ) )) + textureProj(sampler2D(frame, frame_sampler),glint_rect_coord( vec3(texel, 1.0) ,vec2(textureSize(sampler2D(frame, frame_sampler) ,0) ) ) );
    vec4 s = vec4(texture(sampler2DShadow(depthRect, depthRect_sampler),glint_rect_coord( vec3(texel, shadowCoord.z) ,vec2(textureSize(sampler2DShadow(depthRect, depthRect_sampler) ,0) ) ) )) * vec4(texture(sampler2DShadow(ramp, ramp_sampler),glint_1d_shadow_coord( shadowCoord)));
    fragColor = c * s;
}
