#version 450
vec3 glint_1d_array_coord(vec2 p) { return vec3(p.x, 0.5, p.y); }
vec4 glint_1d_array_coord(vec3 p) { return vec4(p.x, 0.5, p.y, p.z); }
vec2 glint_rect_coord(vec2 p, vec2 size) { return p / size; }
vec3 glint_rect_coord(vec3 p, vec2 size) { return vec3(p.xy / size, p.z); }
vec4 glint_rect_coord(vec4 p, vec2 size) { return vec4(p.xy / size, p.zw); }
vec3 glint_1d_shadow_coord(vec3 p) { return vec3(p.x, 0.5, p.z); }
vec4 glint_1d_shadow_coord(vec4 p) { return vec4(p.x, 0.5 * p.w, p.z, p.w); }
ivec3 glint_1d_array_texel(ivec2 p) { return ivec3(p.x, 0, p.y); }
layout(set = 0, binding = 1) uniform texture2D uRect;
layout(set = 0, binding = 2) uniform sampler uRect_sampler;
layout(set = 0, binding = 3) uniform texture2D uRectShadow;
layout(set = 0, binding = 4) uniform samplerShadow uRectShadow_sampler;
layout(set = 0, binding = 5) uniform texture2D uShadow1D;
layout(set = 0, binding = 6) uniform samplerShadow uShadow1D_sampler;
layout(set = 0, binding = 7) uniform texture2DArray uRows;
layout(set = 0, binding = 8) uniform sampler uRows_sampler;
layout(set = 0, binding = 9) uniform texture2DArray uRowShadows;
layout(set = 0, binding = 10) uniform samplerShadow uRowShadows_sampler;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 uModel;
    mat4 uViewProjection;
    float uLayer;
};
layout(location = 0) in vec3 vWorld;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 fragColor;
float rowShadow(texture2DArray s, samplerShadow s_sampler, float x, float ref) {
    return texture(sampler2DArrayShadow(s, s_sampler),glint_1d_array_coord( vec3(x, uLayer, ref) ) );
}

void main() {
    vec2 texel = vUv * vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0));
    vec4 rect = texture(sampler2D(uRect, uRect_sampler),glint_rect_coord( texel,vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0) ) )) + texelFetch(sampler2D(uRect, uRect_sampler), ivec2(texel) ,0)
        + textureProj(sampler2D(uRect, uRect_sampler),glint_rect_coord( vec3(texel, 1.0) ,vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0) ) ) ) + textureOffset(sampler2D(uRect, uRect_sampler),glint_rect_coord( texel,vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0) ) ), ivec2(1, 0))
        + textureGrad(sampler2D(uRect, uRect_sampler),glint_rect_coord( texel,vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0) ) ),glint_rect_coord( vec2(1.0, 0.0) ,vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0) ) ) ,glint_rect_coord( vec2(0.0, 1.0) ,vec2(textureSize(sampler2D(uRect, uRect_sampler) ,0) ) ) );
    float rectLit = texture(sampler2DShadow(uRectShadow, uRectShadow_sampler),glint_rect_coord( vec3(texel, vWorld.z) ,vec2(textureSize(sampler2DShadow(uRectShadow, uRectShadow_sampler) ,0) ) ) );
    float lit1d = texture(sampler2DShadow(uShadow1D, uShadow1D_sampler),glint_1d_shadow_coord( vec3(vUv.x, 0.0, vWorld.z) ) )
        + textureProj(sampler2DShadow(uShadow1D, uShadow1D_sampler),glint_1d_shadow_coord( vec4(vUv.x, 0.0, vWorld.z, 1.0) ) )
        + textureLod(sampler2DShadow(uShadow1D, uShadow1D_sampler),glint_1d_shadow_coord( vec3(vUv.x, 0.0, vWorld.z) ) , 0.0)
        + textureOffset(sampler2DShadow(uShadow1D, uShadow1D_sampler),glint_1d_shadow_coord( vec3(vUv.x, 0.0, vWorld.z) ) ,ivec2( 1,0))
        + float(textureSize(sampler2DShadow(uShadow1D, uShadow1D_sampler), 0) .x);
    vec4 row = texture(sampler2DArray(uRows, uRows_sampler),glint_1d_array_coord( vec2(vUv.x, uLayer) ) ) + textureLod(sampler2DArray(uRows, uRows_sampler),glint_1d_array_coord( vec2(vUv.x, uLayer) ) , 1.0)
        + texelFetch(sampler2DArray(uRows, uRows_sampler),glint_1d_array_texel( ivec2(3, int(uLayer)) ) , 0) + vec4(vec2(textureSize(sampler2DArray(uRows, uRows_sampler), 0) .xz), 0.0, 0.0);
    float rowLit = rowShadow(uRowShadows, uRowShadows_sampler, vUv.x, vWorld.z);
    fragColor = rect * rectLit + row * (lit1d + rowLit);
}
