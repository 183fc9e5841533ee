#ifndef REPROJECTION_H_
#define REPROJECTION_H_

#include "reprojection_color_space.h"

#define REPROJECTION_CLAMP_METHOD_AABB 0
#define REPROJECTION_CLAMP_METHOD_CLAMP 1

#ifndef REPROJECTION_CLAMP_METHOD
#define REPROJECTION_CLAMP_METHOD REPROJECTION_CLAMP_METHOD_AABB
#endif

#define NEIGHBOR_METHOD_5TAP_CROSS 0
#define NEIGHBOR_METHOD_5TAP_DIAMOND 1
#define NEIGHBOR_METHOD_3x3 2
#define NEIGHBOR_METHOD_ROUNDED_CORNER 3
#define NEIGHBOR_METHOD_VARIANCE 4

#ifndef NEIGHBOR_METHOD
#define NEIGHBOR_METHOD NEIGHBOR_METHOD_VARIANCE
#endif

#define NEAREST_METHOD_5TAP_CROSS 0
#define NEAREST_METHOD_5TAP_DIAMOND 1
#define NEAREST_METHOD_3x3 2

#ifndef NEAREST_METHOD
#define NEAREST_METHOD NEAREST_METHOD_3x3
#endif

mediump vec3 clamp_box(mediump vec3 color, mediump vec3 lo, mediump vec3 hi)
{
#if REPROJECTION_CLAMP_METHOD == REPROJECTION_CLAMP_METHOD_AABB
    mediump vec3 center = 0.5 * (lo + hi);
    mediump vec3 radius = max(0.5 * (hi - lo), vec3(0.0001));
    mediump vec3 v = color - center;
    mediump vec3 units = v / radius;
    mediump vec3 a_units = abs(units);
    mediump float max_unit = max(max(a_units.x, a_units.y), a_units.z);
	mediump vec3 result;
    if (max_unit > 1.0)
        result = center + v / max_unit;
    else
        result = color;
	return result;
#elif REPROJECTION_CLAMP_METHOD == REPROJECTION_CLAMP_METHOD_CLAMP
    return clamp(color, lo, hi);
#else
#error "No clamp method selected."
#endif
}

mediump vec3 clamp_history4(
        mediump vec3 color,
        mediump vec3 c0,
        mediump vec3 c1,
        mediump vec3 c2,
        mediump vec3 c3)
{
    mediump vec3 lo = c0;
    mediump vec3 hi = c0;
    lo = min(lo, c1);
    lo = min(lo, c2);
    lo = min(lo, c3);
    hi = max(hi, c1);
    hi = max(hi, c2);
    hi = max(hi, c3);
    return clamp_box(color, lo, hi);
}

#define SAMPLE_CURRENT(tex, uv, x, y) HDRColorSpaceToTAA(textureLodOffset(tex, uv, 0.0, ivec2(x, y)).rgb)

#if NEIGHBOR_METHOD == NEIGHBOR_METHOD_5TAP_CROSS
	#define NEED_CROSS 1
	#define NEED_DIAMOND 0
	#define NEED_MINMAX 1
	#define NEED_CORNER_ROUNDING 0
	#define NEED_VARIANCE 0
#elif NEIGHBOR_METHOD == NEIGHBOR_METHOD_5TAP_DIAMOND
	#define NEED_CROSS 0
	#define NEED_DIAMOND 1
	#define NEED_MINMAX 1
	#define NEED_CORNER_ROUNDING 0
	#define NEED_VARIANCE 0
#elif NEIGHBOR_METHOD == NEIGHBOR_METHOD_3x3
	#define NEED_CROSS 1
	#define NEED_DIAMOND 1
	#define NEED_MINMAX 1
	#define NEED_CORNER_ROUNDING 0
	#define NEED_VARIANCE 0
#elif NEIGHBOR_METHOD == NEIGHBOR_METHOD_ROUNDED_CORNER
	#define NEED_CROSS 1
	#define NEED_DIAMOND 1
	#define NEED_MINMAX 1
	#define NEED_CORNER_ROUNDING 1
	#define NEED_VARIANCE 0
#elif NEIGHBOR_METHOD == NEIGHBOR_METHOD_VARIANCE
	#define NEED_CROSS 1
	#define NEED_DIAMOND 1
	#define NEED_MINMAX 0
	#define NEED_CORNER_ROUNDING 0
	#define NEED_VARIANCE 1
#else
#error "Unknown neighbor method."
#endif

mediump vec3 clamp_history_box(mediump vec3 history_color,
                               mediump sampler2D Current,
                               vec2 UV,
                               mediump vec3 c11,
                               mediump float gamma)
{
#if NEED_MINMAX
	mediump vec3 lo = c11;
	mediump vec3 hi = c11;
#endif

#if NEED_CROSS
    mediump vec3 c01 = SAMPLE_CURRENT(Current, UV, -1, 0);
    mediump vec3 c21 = SAMPLE_CURRENT(Current, UV, +1, 0);
    mediump vec3 c10 = SAMPLE_CURRENT(Current, UV, 0, -1);
    mediump vec3 c12 = SAMPLE_CURRENT(Current, UV, 0, +1);
#if NEED_MINMAX
    lo = min(lo, c01);
    lo = min(lo, c21);
    lo = min(lo, c10);
    lo = min(lo, c12);
    hi = max(hi, c01);
    hi = max(hi, c21);
    hi = max(hi, c10);
    hi = max(hi, c12);
#endif
#endif

#if NEED_CORNER_ROUNDING
    mediump vec3 corner_lo = lo;
	mediump vec3 corner_hi = hi;
#endif

#if NEED_DIAMOND
    mediump vec3 c00 = SAMPLE_CURRENT(Current, UV, -1, -1);
    mediump vec3 c22 = SAMPLE_CURRENT(Current, UV, +1, +1);
    mediump vec3 c02 = SAMPLE_CURRENT(Current, UV, -1, +1);
    mediump vec3 c20 = SAMPLE_CURRENT(Current, UV, +1, -1);
#if NEED_MINMAX
    lo = min(lo, c00);
    lo = min(lo, c22);
    lo = min(lo, c02);
    lo = min(lo, c20);
    hi = max(hi, c00);
    hi = max(hi, c22);
    hi = max(hi, c02);
    hi = max(hi, c20);
#endif
#endif

#if NEED_CORNER_ROUNDING
	lo = 0.5 * (corner_lo + lo);
	hi = 0.5 * (corner_hi + hi);
#endif

#if NEED_VARIANCE
    vec3 m1 = (
        c00 + 2.0 * c01 + c02 +
        2.0 * c10 + 4.0 * c11 + 2.0 * c12 +
        c20 + 2.0 * c21 + c22) / 16.0;
    vec3 m2 =
        c00 * c00 + 2.0 * c01 * c01 + c02 * c02 +
        2.0 * c10 * c10 + 4.0 * c11 * c11 + 2.0 * c12 * c12 +
        c20 * c20 + 2.0 * c21 * c21 + c22 * c22;
    vec3 variance = max(m2 / 16.0 - m1 * m1, 0.0);
    mediump vec3 sigma = sqrt(variance);
    #if NEED_MINMAX
        lo = max(lo, m1 - gamma * sigma);
        hi = min(hi, m1 + gamma * sigma);
    #else
        mediump vec3 lo = m1 - gamma * sigma;
        mediump vec3 hi = m1 + gamma * sigma;
    #endif
#endif

    return clamp_box(history_color, lo, hi);
}

float sample_nearest_depth_box(sampler2D Depth, vec2 UV, vec2 inv_resolution)
{
#if NEAREST_METHOD == NEAREST_METHOD_5TAP_CROSS
	// Sample nearest "velocity" from cross.
    // We reproject using depth buffer instead here.
    vec2 ShiftUV = UV - 0.5 * inv_resolution;
    vec3 quad0 = textureGather(Depth, ShiftUV).xyz;
    vec2 quad1 = textureGatherOffset(Depth, ShiftUV, ivec2(1)).xz;
    vec2 max0 = max(quad0.xy, quad1);
    float result = max(max0.x, max0.y);
    return max(result, quad0.z);
#elif NEAREST_METHOD == NEAREST_METHOD_5TAP_DIAMOND
	float d0 = textureLodOffset(Depth, UV, 0.0, ivec2(-1, -1)).x;
	float d1 = textureLodOffset(Depth, UV, 0.0, ivec2(+1, -1)).x;
	float d2 = textureLodOffset(Depth, UV, 0.0, ivec2(-1, +1)).x;
	float d3 = textureLodOffset(Depth, UV, 0.0, ivec2(+1, +1)).x;
	float d4 = textureLod(Depth, UV, 0.0).x;
	return max(d4, max(max(d0, d1), max(d2, d3)));
#elif NEAREST_METHOD == NEAREST_METHOD_3x3
    vec2 ShiftUV = UV - 0.5 * inv_resolution;
    vec4 quad0 = textureGather(Depth, ShiftUV, 0);
    vec2 quad1 = textureGatherOffset(Depth, ShiftUV, ivec2(1, 0), 0).yz;
    vec2 quad2 = textureGatherOffset(Depth, ShiftUV, ivec2(0, 1), 0).xy;
    float quad3 = textureLodOffset(Depth, UV, 0.0, ivec2(1)).x;
	vec4 m0 = max(quad0, vec4(quad1, quad2));
    vec2 m1 = max(m0.xy, m0.zw);
    float m2 = max(m1.x, m1.y);
    return max(m2, quad3);
#else
#error "Unknown nearest method."
#endif
}

vec3 sample_nearest_velocity(sampler2D Depth, sampler2D MVs, vec2 UV, vec2 inv_resolution)
{
#if NEAREST_METHOD == NEAREST_METHOD_5TAP_CROSS
    vec2 ShiftUV = UV - 0.5 * inv_resolution;
    vec3 depth_quad0 = textureGather(Depth, ShiftUV).xyz;
    vec2 depth_quad1 = textureGatherOffset(Depth, ShiftUV, ivec2(1)).xz;

    vec3 mvx_quad0 = textureGather(MVs, ShiftUV, 0).xyz;
    vec2 mvx_quad1 = textureGatherOffset(MVs, ShiftUV, ivec2(1), 0).xz;
    vec3 mvy_quad0 = textureGather(MVs, ShiftUV, 1).xyz;
    vec2 mvy_quad1 = textureGatherOffset(MVs, ShiftUV, ivec2(1), 1).xz;

    vec2 mv = vec2(mvx_quad0.x, mvy_quad0.x);
    float d = depth_quad0.x;

    if (depth_quad0.y > d) { mv = vec2(mvx_quad0.y, mvy_quad0.y); d = depth_quad0.y; }
    if (depth_quad0.z > d) { mv = vec2(mvx_quad0.z, mvy_quad0.z); d = depth_quad0.z; }
    if (depth_quad1.x > d) { mv = vec2(mvx_quad1.x, mvy_quad1.x); d = depth_quad1.x; }
    if (depth_quad1.y > d) { mv = vec2(mvx_quad1.y, mvy_quad1.y); d = depth_quad1.y; }
    return vec3(mv, d);
#elif NEAREST_METHOD == NEAREST_METHOD_5TAP_DIAMOND
    float d = textureLod(Depth, UV, 0.0).x;
    float d0 = textureLodOffset(Depth, UV, 0.0, ivec2(-1, -1)).x;
	float d1 = textureLodOffset(Depth, UV, 0.0, ivec2(+1, -1)).x;
	float d2 = textureLodOffset(Depth, UV, 0.0, ivec2(-1, +1)).x;
	float d3 = textureLodOffset(Depth, UV, 0.0, ivec2(+1, +1)).x;

    vec2 mv = textureLod(MVs, UV, 0.0).xy;
    vec2 mv0 = textureLodOffset(MVs, UV, 0.0, ivec2(-1, -1)).xy;
    vec2 mv1 = textureLodOffset(MVs, UV, 0.0, ivec2(+1, -1)).xy;
    vec2 mv2 = textureLodOffset(MVs, UV, 0.0, ivec2(-1, +1)).xy;
    vec2 mv3 = textureLodOffset(MVs, UV, 0.0, ivec2(+1, +1)).xy;

    if (d0 > d) { mv = mv0; d = d0; }
    if (d1 > d) { mv = mv1; d = d1; }
    if (d2 > d) { mv = mv2; d = d2; }
    if (d3 > d) { mv = mv3; d = d3; }
    return vec3(mv, d);
#elif NEAREST_METHOD == NEAREST_METHOD_3x3
    vec2 mv = textureLodOffset(MVs, UV, 0.0, ivec2(1)).xy;
    float d = textureLodOffset(Depth, UV, 0.0, ivec2(1)).x;

    vec2 ShiftUV = UV - 0.5 * inv_resolution;
    vec4 quad0 = textureGather(Depth, ShiftUV, 0);
    vec2 quad1 = textureGatherOffset(Depth, ShiftUV, ivec2(1, 0), 0).yz;
    vec2 quad2 = textureGatherOffset(Depth, ShiftUV, ivec2(0, 1), 0).xy;

    vec4 mvx_quad0 = textureGather(MVs, ShiftUV, 0);
    vec2 mvx_quad1 = textureGatherOffset(MVs, ShiftUV, ivec2(1, 0), 0).yz;
    vec2 mvx_quad2 = textureGatherOffset(MVs, ShiftUV, ivec2(0, 1), 0).xy;

    vec4 mvy_quad0 = textureGather(MVs, ShiftUV, 1);
    vec2 mvy_quad1 = textureGatherOffset(MVs, ShiftUV, ivec2(1, 0), 1).yz;
    vec2 mvy_quad2 = textureGatherOffset(MVs, ShiftUV, ivec2(0, 1), 1).xy;

    if (quad0.x > d) { mv = vec2(mvx_quad0.x, mvy_quad0.x); d = quad0.x; }
    if (quad0.y > d) { mv = vec2(mvx_quad0.y, mvy_quad0.y); d = quad0.y; }
    if (quad0.z > d) { mv = vec2(mvx_quad0.z, mvy_quad0.z); d = quad0.z; }
    if (quad0.w > d) { mv = vec2(mvx_quad0.w, mvy_quad0.w); d = quad0.w; }
    if (quad1.x > d) { mv = vec2(mvx_quad1.x, mvy_quad1.x); d = quad1.x; }
    if (quad1.y > d) { mv = vec2(mvx_quad1.y, mvy_quad1.y); d = quad1.y; }
    if (quad2.x > d) { mv = vec2(mvx_quad2.x, mvy_quad2.x); d = quad2.x; }
    if (quad2.y > d) { mv = vec2(mvx_quad2.y, mvy_quad2.y); d = quad2.y; }
	return vec3(mv, d);
#endif
}

// From: https://gist.github.com/TheRealMJP/c83b8c0f46b63f3a88a5986f4fa982b1
mediump vec3 sample_catmull_rom(mediump sampler2D tex, vec2 uv, vec4 rt_dimensions)
{
    // We're going to sample a a 4x4 grid of texels surrounding the target UV coordinate. We'll do this by rounding
    // down the sample location to get the exact center of our "starting" texel. The starting texel will be at
    // location [1, 1] in the grid, where [0, 0] is the top left corner.
    vec2 samplePos = uv * rt_dimensions.zw;
    vec2 texPos1 = floor(samplePos - 0.5) + 0.5;

    // Compute the fractional offset from our starting texel to our original sample location, which we'll
    // feed into the Catmull-Rom spline function to get our filter weights.
    vec2 f = samplePos - texPos1;

    // Compute the Catmull-Rom weights using the fractional offset that we calculated earlier.
    // These equations are pre-expanded based on our knowledge of where the texels will be located,
    // which lets us avoid having to evaluate a piece-wise function.
    vec2 w0 = f * (-0.5 + f * (1.0 - 0.5 * f));
    vec2 w1 = 1.0 + f * f * (-2.5 + 1.5 * f);
    vec2 w2 = f * (0.5 + f * (2.0 - 1.5 * f));
    vec2 w3 = f * f * (-0.5 + 0.5 * f);

    // Work out weighting factors and sampling offsets that will let us use bilinear filtering to
    // simultaneously evaluate the middle 2 samples from the 4x4 grid.
    vec2 w12 = w1 + w2;
    vec2 offset12 = w2 / (w1 + w2);

    // Compute the final UV coordinates we'll use for sampling the texture
    vec2 texPos0 = texPos1 - 1.0;
    vec2 texPos3 = texPos1 + 2.0;
    vec2 texPos12 = texPos1 + offset12;

    texPos0 *= rt_dimensions.xy;
    texPos3 *= rt_dimensions.xy;
    texPos12 *= rt_dimensions.xy;

    mediump vec3 result = vec3(0.0);
    result += textureLod(tex, texPos0, 0.0).rgb * w0.x * w0.y;
    result += textureLod(tex, vec2(texPos12.x, texPos0.y), 0.0).rgb * w12.x * w0.y;
    result += textureLod(tex, vec2(texPos3.x, texPos0.y), 0.0).rgb * w3.x * w0.y;

    result += textureLod(tex, vec2(texPos0.x, texPos12.y), 0.0).rgb * w0.x * w12.y;
    result += textureLod(tex, texPos12, 0.0).rgb * w12.x * w12.y;
    result += textureLod(tex, vec2(texPos3.x, texPos12.y), 0.0).rgb * w3.x * w12.y;

    result += textureLod(tex, vec2(texPos0.x, texPos3.y), 0.0).rgb * w0.x * w3.y;
    result += textureLod(tex, vec2(texPos12.x, texPos3.y), 0.0).rgb * w12.x * w3.y;
    result += textureLod(tex, texPos3, 0.0).rgb * w3.x * w3.y;

    return result;
}
#endif
