#ifndef MESHLET_RENDER_H_
#define MESHLET_RENDER_H_

#include "global_bindings.h"
#include "meshlet_render_types.h"
#include "affine.h"

layout(set = 0, binding = BINDING_GLOBAL_SCENE_MESHLET_CLUSTER_BOUNDS, std430) readonly buffer Bounds
{
	Bound data[];
} bounds;

layout(set = 0, binding = BINDING_GLOBAL_SCENE_NODE_AABBS, std430) readonly buffer AABBSSBO
{
	AABB data[];
} aabb;

layout(set = 0, binding = BINDING_GLOBAL_SCENE_NODE_TRANSFORMS, std430) readonly buffer Transforms
{
	mat_affine data[];
} transforms;

#if MESHLET_RENDER_PHASE == 2
layout(set = 0, binding = BINDING_GLOBAL_SCENE_MESHLET_HIZ) uniform texture2D uHiZDepth;
#endif

layout(set = 0, binding = BINDING_GLOBAL_SCENE_TASK_BUFFER, std430) readonly buffer Tasks
{
	MeshAssetDrawTaskInfo data[];
} task_info;

#include "meshlet_ubos.h"

#if MESHLET_RENDER_PHASE > 0
layout(set = 0, binding = BINDING_GLOBAL_SCENE_OCCLUSION_STATE, std430) buffer OccluderState
{
	uint data[];
} occluders;
#endif

vec3 view_transform_yz_flip(vec3 pos)
{
	vec3 view = (frustum.view * vec4(pos, 1.0)).xyz;
	// Rearrange -Z to +Z.
	// Apply Y flip here.
	view.yz = -view.yz;
	return view;
}

#if MESHLET_RENDER_PHASE == 2
bool hiz_cull(vec2 view_range_x, vec2 view_range_y, float closest_z)
{
	// Viewport scale first applies any projection scale in X/Y (without Y flip).
	// The scale also does viewport size / 2 and then offsets into integer window coordinates.
	vec2 range_x = view_range_x * frustum.viewport_scale_bias.x + frustum.viewport_scale_bias.z;
	vec2 range_y = view_range_y * frustum.viewport_scale_bias.y + frustum.viewport_scale_bias.w;

	ivec2 ix = ivec2(range_x);
	ivec2 iy = ivec2(range_y);

	ix.x = clamp(ix.x, 0, frustum.hiz_resolution.x - 1);
	ix.y = clamp(ix.y, ix.x, frustum.hiz_resolution.x - 1);
	iy.x = clamp(iy.x, 0, frustum.hiz_resolution.y - 1);
	iy.y = clamp(iy.y, iy.x, frustum.hiz_resolution.y - 1);

	// We need to sample from a LOD where there is at most one texel delta
	// between lo/hi values.
	int max_delta = max(ix.y - ix.x, iy.y - iy.x);
	int lod = clamp(findMSB(max_delta - 1) + 1, frustum.hiz_min_lod, frustum.hiz_max_lod);
	ivec2 lod_max_coord = max(frustum.hiz_resolution >> lod, ivec2(1)) - 1;
	ix = min(ix >> lod, lod_max_coord.xx);
	iy = min(iy >> lod, lod_max_coord.yy);

	ivec2 hiz_coord = ivec2(ix.x, iy.x);

	// We didn't write the top LOD.
	lod -= frustum.hiz_min_lod;

	float d = texelFetch(uHiZDepth, hiz_coord, lod).x;
	bool nx = ix.y != ix.x;
	bool ny = iy.y != iy.x;
	if (nx)
		d = max(d, texelFetchOffset(uHiZDepth, hiz_coord, lod, ivec2(1, 0)).x);
	if (ny)
		d = max(d, texelFetchOffset(uHiZDepth, hiz_coord, lod, ivec2(0, 1)).x);
	if (nx && ny)
		d = max(d, texelFetchOffset(uHiZDepth, hiz_coord, lod, ivec2(1, 1)).x);

	return closest_z < d;
}
#endif

vec2 project_sphere_flat(float view_xy, float view_z, float radius)
{
	float len = length(vec2(view_xy, view_z));
	float sin_xy = radius / len;

	float cos_xy = sqrt(1.0 - sin_xy * sin_xy);
	vec2 rot_lo = mat2(cos_xy, sin_xy, -sin_xy, cos_xy) * vec2(view_xy, view_z);
	vec2 rot_hi = mat2(cos_xy, -sin_xy, +sin_xy, cos_xy) * vec2(view_xy, view_z);

	return vec2(rot_lo.x / rot_lo.y, rot_hi.x / rot_hi.y);
}

layout(constant_id = 0) const bool ORTHO = false;

#if MESHLET_RENDER_PHASE == 2
bool cluster_cull_hiz(vec3 bound_center, float effective_radius)
{
	vec3 view = view_transform_yz_flip(bound_center);
	bool ret = true;

	// Ensure there is no clipping against near plane.
	// If the sphere is close enough, we accept it.
	// There is no effective near plane in ORTHO.
	if (ORTHO || view.z > effective_radius + 0.1)
	{
		vec2 range_x, range_y;

		if (ORTHO)
		{
			range_x = view.x + vec2(-effective_radius, effective_radius);
			range_y = view.y + vec2(-effective_radius, effective_radius);
		}
		else
		{
			// Have to project in view space since the sphere is still a sphere.
			range_x = project_sphere_flat(view.x, view.z, effective_radius);
			range_y = project_sphere_flat(view.y, view.z, effective_radius);
		}
		ret = hiz_cull(range_x, range_y, view.z - effective_radius);
	}

	return ret;
}
#endif

bool cluster_cull(mat_affine M, Bound bound, vec3 camera_pos)
{
	vec3 bound_center = mul(M, bound.center_radius.xyz);

	mat3 M3 = mat_affine_to_transposed3x3(M);
	mat3 MT = transpose(M3);
	float s0 = dot(MT[0], MT[0]);
	float s1 = dot(MT[1], MT[1]);
	float s2 = dot(MT[2], MT[2]);

	float max_scale_factor = sqrt(max(max(s0, s1), s2));
	float effective_radius = bound.center_radius.w * max_scale_factor;

	// Cluster cone cull.
	bool ret = true;

	vec4 cone = bound.cone;
	if (cone.w < 1.0)
	{
		cone = vec4(normalize(cone.xyz * M3), cone.w);
		ret = dot(bound_center - camera_pos, cone.xyz) <= cone.w * length(bound_center - camera_pos) + effective_radius;
	}

	for (int i = 0; i < 6 && ret; i++)
	{
		vec4 p = frustum.planes[i];
		if (dot(vec4(bound_center, 1.0), p) < -effective_radius)
			ret = false;
	}

#if MESHLET_RENDER_PHASE == 2
	if (ret)
		ret = cluster_cull_hiz(bound_center, effective_radius);
#endif

	return ret;
}

bool frustum_cull(vec3 lo, vec3 hi)
{
	bool ret = true;
	for (int i = 0; i < 6 && ret; i++)
	{
		vec4 p = frustum.planes[i];
		bvec3 high_mask = greaterThan(p.xyz, vec3(0.0));
		vec3 max_coord = mix(lo, hi, high_mask);
		if (dot(vec4(max_coord, 1.0), p) < 0.0)
			ret = false;
	}

#if MESHLET_RENDER_PHASE == 2
	// Very crude cull, but only way to get anything resembling culling of skinned meshes.
	if (ret)
		ret = cluster_cull_hiz(0.5 * (lo + hi), 0.5 * length(hi - lo));
#endif

	return ret;
}

#endif