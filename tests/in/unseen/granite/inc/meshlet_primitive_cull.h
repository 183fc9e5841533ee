#ifndef MESHLET_PRIMITIVE_CULL_H_
#define MESHLET_PRIMITIVE_CULL_H_

#define CULL_MODE_WG32 0
#define CULL_MODE_GENERIC 1

#if MESHLET_PRIMITIVE_CULL_WAVE32
#define CULL_MODE CULL_MODE_WG32
#else
#define CULL_MODE CULL_MODE_GENERIC
#endif

#if CULL_MODE == CULL_MODE_WG32
uint shared_active_vert_count_total;
uint shared_active_prim_count_total;
uint shared_active_vert_mask;
uint shared_active_prim_offset;
#else
shared uint shared_active_vert_count_total;
shared uint shared_active_prim_count_total;
shared uint shared_active_vert_mask;
shared uint shared_active_prim_mask;
shared vec2 shared_window_positions[gl_WorkGroupSize.x];
shared uint8_t shared_clip_code[gl_WorkGroupSize.x];
#endif

const uint CLIP_CODE_INACCURATE = 1 << 0;
const uint CLIP_CODE_NEGATIVE_W = 1 << 1;
const uint CLIP_CODE_NEGATIVE_X = 1 << 2;
const uint CLIP_CODE_NEGATIVE_Y = 1 << 3;
const uint CLIP_CODE_POSITIVE_X = 1 << 4;
const uint CLIP_CODE_POSITIVE_Y = 1 << 5;
const uint CLIP_CODE_PLANES = uint(-1) & ~CLIP_CODE_INACCURATE;

#if CULL_MODE == CULL_MODE_WG32
uint compacted_vertex_output(uint index)
{
    return bitCount(bitfieldExtract(shared_active_vert_mask, 0, int(index)));
}

uint meshlet_compacted_vertex_output()
{
    return compacted_vertex_output(gl_SubgroupInvocationID);
}

uint compacted_index_output()
{
    return shared_active_prim_offset;
}

bool meshlet_lane_has_active_vert()
{
    return (shared_active_vert_mask & (1u << gl_SubgroupInvocationID)) != 0u;
}
#else
uint compacted_vertex_output(uint index)
{
    return bitCount(bitfieldExtract(shared_active_vert_mask, 0, int(index)));
}

uint meshlet_compacted_vertex_output()
{
    return compacted_vertex_output(gl_LocalInvocationIndex);
}

uint compacted_index_output()
{
    return bitCount(bitfieldExtract(shared_active_prim_mask, 0, int(gl_LocalInvocationIndex)));
}

bool meshlet_lane_has_active_vert()
{
    return bitfieldExtract(shared_active_vert_mask, int(gl_LocalInvocationIndex), 1) != 0;
}
#endif

uvec3 remap_index_buffer(uvec3 prim)
{
    return uvec3(compacted_vertex_output(prim.x), compacted_vertex_output(prim.y), compacted_vertex_output(prim.z));
}

float cross2d(vec2 a, vec2 b)
{
    return a.x * b.y - a.y * b.x;
}

bool cull_triangle(vec2 a, vec2 b, vec2 c, float winding)
{
    // To be completely accurate, this should be done in fixed point,
    // but we can YOLO a bit since glitches in extreme edge cases are considered okay.
    precise vec2 ab = b - a;
    precise vec2 ac = c - a;

    // This is 100% accurate as long as the primitive is no larger than ~4k subpixels, i.e. 16x16 pixels.
    // Normally, we'd be able to do GEQ test, but GE test is conservative, even with FP error in play.
    precise float pos_area = ab.y * ac.x * winding;
    precise float neg_area = ab.x * ac.y * winding;

    // This check should be done in snapped coordinate space (which we cannot realistically get),
    // but in practice this is fine.
    bool active_primitive = pos_area >= neg_area;

    if (active_primitive)
    {
        // Micropoly test.
        // Assume a safety band of one subpixel.
        vec2 bb_lo = min(min(a, b), c) - 1.0 / 256.0;
        vec2 bb_hi = max(max(a, b), c) + 1.0 / 256.0;

        vec2 lo = floor(bb_lo);
        vec2 hi = floor(bb_hi);

        // Does not show any meaningful uplift, but number of micro polys is heavily reduced at least.
#define RASTER_CULLING_TEST 1

#if RASTER_CULLING_TEST
        vec2 delta = hi - lo;
        if (all(equal(delta, vec2(1.0))))
        {
            // Micropoly raster. There is only one pixel that could have coverage. Test it.
            // Pixel center, we accounted for half pixel offset in the viewport transform already,
            // so the integer position == sample point.
            // We're working in whole subpixels here.
            vec2 p = hi;
            vec2 bc = c - b;

            vec2 ap = p - a;
            vec2 bp = p - b;
            vec2 cp = p - c;

            // Use same winding as input.
            float d0 = cross2d(ap, ab);
            float d1 = cross2d(bp, bc);
            float d2 = cross2d(ac, cp);

            // Error estimate of the raster test. At most, ab.x will be off by one subpixel's worth.
            // We might have made an error where we rounded a.x in the wrong direction (~0.5 subpixel error),
            // as well as b.x (~0.5 subpixel error), for a total of 1 subpixel error.
            // So with the cross product: ab.x * ap.y - ab.y * ap.x, the maximum error is approx:
            // (abs(ap.y) + abs(ap.x)) / 256.0.
            //float a_error = -abs(ap.x) - abs(ap.y);
            //float b_error = -abs(bp.x) - abs(bp.y);
            //float c_error = -abs(cp.x) - abs(cp.y);
            //active_primitive = all(greaterThanEqual(vec3(d0, d1, d2), (1.0 / 256.0) * vec3(a_error, b_error, c_error)));

            // Simplified conservative estimate based on bounding box. Any vector to P cannot be greater than BB distance.
            float error_x = bb_hi.x - bb_lo.x;
            float error_y = bb_hi.y - bb_lo.y;
            float minimum_plane = (-1.0 / 256.0) * (error_x + error_y);
            active_primitive = all(greaterThanEqual(vec3(d0, d1, d2), vec3(minimum_plane)));
        }
        else
#endif
        {
            active_primitive = all(notEqual(lo, hi));
        }
    }

    return active_primitive;
}

#if CULL_MODE == CULL_MODE_GENERIC
void meshlet_init_shared()
{
    if (gl_LocalInvocationIndex == 0)
    {
        shared_active_vert_mask = 0;
        shared_active_prim_mask = 0;
    }
}
#endif

uint meshlet_get_meshlet_index()
{
	return gl_WorkGroupID.y;
}

uint meshlet_get_sublet_index()
{
    return gl_WorkGroupID.x;
}

void meshlet_emit_primitive(uvec3 prim, vec4 clip_pos, vec4 viewport, float winding)
{
    vec2 c = clip_pos.xy / clip_pos.w;

    uint clip_code = clip_pos.w <= 0.0 ? CLIP_CODE_NEGATIVE_W : 0;
    if (any(greaterThan(abs(c), vec2(4.0))))
        clip_code |= CLIP_CODE_INACCURATE;
    if (c.x <= -1.0)
        clip_code |= CLIP_CODE_NEGATIVE_X;
    if (c.y <= -1.0)
        clip_code |= CLIP_CODE_NEGATIVE_Y;
    if (c.x >= 1.0)
        clip_code |= CLIP_CODE_POSITIVE_X;
    if (c.y >= 1.0)
        clip_code |= CLIP_CODE_POSITIVE_Y;

    vec2 window = c * viewport.zw + viewport.xy;

#if CULL_MODE != CULL_MODE_GENERIC
	vec2 window_a = subgroupShuffle(window, prim.x);
	vec2 window_b = subgroupShuffle(window, prim.y);
	vec2 window_c = subgroupShuffle(window, prim.z);
    uint code_a = subgroupShuffle(clip_code, prim.x);
    uint code_b = subgroupShuffle(clip_code, prim.y);
    uint code_c = subgroupShuffle(clip_code, prim.z);
#else
    meshlet_init_shared();
    shared_window_positions[gl_LocalInvocationIndex] = window;
    shared_clip_code[gl_LocalInvocationIndex] = uint8_t(clip_code);

    barrier();

    uint code_a = shared_clip_code[prim.x];
    uint code_b = shared_clip_code[prim.y];
    uint code_c = shared_clip_code[prim.z];
#endif

    uint or_code = code_a | code_b | code_c;
    uint and_code = code_a & code_b & code_c;

    bool culled_planes = (and_code & CLIP_CODE_PLANES) != 0;

    // Reject culling results if we have partial W clip.
    if (((or_code ^ and_code) & CLIP_CODE_NEGATIVE_W) != 0)
        culled_planes = false;

    bool is_active_prim = false;

    if (!culled_planes)
    {
        is_active_prim = (or_code & (CLIP_CODE_INACCURATE | CLIP_CODE_NEGATIVE_W)) != 0;

        if (!is_active_prim)
        {
#if CULL_MODE == CULL_MODE_GENERIC
            vec2 window_a = shared_window_positions[prim.x];
            vec2 window_b = shared_window_positions[prim.y];
            vec2 window_c = shared_window_positions[prim.z];
#endif
            is_active_prim = cull_triangle(window_a, window_b, window_c, winding);
        }
    }

	uint vert_mask = 0u;
	if (is_active_prim)
		vert_mask = (1u << prim.x) | (1u << prim.y) | (1u << prim.z);

#if CULL_MODE == CULL_MODE_WG32
    uvec4 prim_ballot = subgroupBallot(is_active_prim);
    shared_active_prim_offset = subgroupBallotExclusiveBitCount(prim_ballot);
    shared_active_vert_mask = subgroupOr(vert_mask);
    shared_active_prim_count_total = subgroupBallotBitCount(prim_ballot);
	shared_active_vert_count_total = bitCount(shared_active_vert_mask);
#else
	if (is_active_prim)
	{
		atomicOr(shared_active_prim_mask, 1u << gl_LocalInvocationIndex);
		atomicOr(shared_active_vert_mask, vert_mask);
	}

    barrier();

    if (gl_LocalInvocationIndex == 0)
    {
        shared_active_prim_count_total = bitCount(shared_active_prim_mask);
        shared_active_vert_count_total = bitCount(shared_active_vert_mask);
    }

    barrier();
#endif

    SetMeshOutputsEXT(shared_active_vert_count_total, shared_active_prim_count_total);

    if (is_active_prim)
    {
#ifdef MESHLET_PRIMITIVE_CULL_SHARED_INDEX
	    MESHLET_PRIMITIVE_CULL_SHARED_INDEX[compacted_index_output()] = pack32(u8vec4(remap_index_buffer(prim), 0));
#else
	    gl_PrimitiveTriangleIndicesEXT[compacted_index_output()] = remap_index_buffer(prim);
#endif
    }
}

#endif
