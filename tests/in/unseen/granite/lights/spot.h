#ifndef SPOT_LIGHT_H_
#define SPOT_LIGHT_H_

#include "pbr.h"
#include "clusterer_data.h"

#ifdef POSITIONAL_LIGHTS_SHADOW

#ifdef POSITIONAL_SHADOW_VSM
#include "vsm.h"
layout(set = SPOT_LIGHT_SHADOW_ATLAS_SET, binding = 0) uniform texture2D uSpotShadowAtlas[];
#else
#include "pcf.h"
layout(set = SPOT_LIGHT_SHADOW_ATLAS_SET, binding = 0) uniform texture2D uSpotShadowAtlas[];
#endif
#endif

#if defined(CLUSTERER_GLOBAL)
	#define SPOT_DATA(index) cluster_global_transforms.lights[index]
	#define SPOT_SHADOW_TRANSFORM(index) cluster_global_transforms.shadow[index]
#else
	#define SPOT_DATA(index) cluster_transforms.lights[index]
	#define SPOT_SHADOW_TRANSFORM(index) cluster_transforms.shadow[index]
#endif

mediump float spot_scatter_phase_function(mediump float VoL)
{
	// Very crude :)
	return 0.55 - 0.45 * VoL;
}

const float MIN_SPOT_DIST = 0.1;

mediump vec3 compute_spot_color(int index, PositionalLightInfo spot, vec3 world_pos, out mediump vec3 light_dir)
{
	vec3 light_pos = spot.position;
	vec3 light_primary_direction = spot.direction;

	mediump vec3 light_dir_full = light_pos - world_pos;
	light_dir = normalize(light_dir_full);
	mediump float light_dist = max(MIN_SPOT_DIST, length(light_dir_full));
	mediump float cone_angle = dot(normalize(world_pos - light_pos), light_primary_direction);
	mediump vec2 spot_scale_bias = unpackHalf2x16(spot.spot_scale_bias);
	mediump float cone_falloff = clamp(cone_angle * spot_scale_bias.x + spot_scale_bias.y, 0.0, 1.0);
	cone_falloff *= cone_falloff;
	cone_falloff *= 1.0 - smoothstep(0.9, 1.0, light_dist * spot.inv_radius);

	mediump vec3 spot_color;
	if (cone_falloff > 0.0)
	{
#ifdef POSITIONAL_LIGHTS_SHADOW
	#ifdef POSITIONAL_SHADOW_VSM
		vec4 spot_shadow_clip = SPOT_SHADOW_TRANSFORM(index) * vec4(world_pos, 1.0);
		vec2 shadow_uv = spot_shadow_clip.xy / spot_shadow_clip.w;
		#if defined(CLUSTERER_GLOBAL)
			vec2 shadow_moments = textureLod(sampler2D(uSpotShadowAtlas[index + cluster_global_transforms.desc_offset],
											  LinearClampSampler),
									shadow_uv, 0.0).xy;
		#else
			vec2 shadow_moments = textureLod(nonuniformEXT(sampler2D(uSpotShadowAtlas[index], LinearClampSampler)), shadow_uv, 0.0).xy;
		#endif
		float shadow_z = dot(light_primary_direction, world_pos - light_pos);
		mediump float shadow_falloff = vsm(shadow_z, shadow_moments);
	#else
		vec4 spot_shadow_clip = SPOT_SHADOW_TRANSFORM(index) * vec4(world_pos, 1.0);
		mediump float shadow_falloff;
		#if defined(CLUSTERER_GLOBAL)
			shadow_falloff = textureProjLod(sampler2DShadow(uSpotShadowAtlas[index + cluster_global_transforms.desc_offset],
												   LinearShadowSampler),
								   spot_shadow_clip, 0.0);
		#else
			SAMPLE_PCF_KERNEL_BINDLESS(shadow_falloff, uSpotShadowAtlas, index, spot_shadow_clip);
		#endif
	#endif
#else
		const float shadow_falloff = 1.0;
#endif
		spot_color = spot.color * ((cone_falloff * shadow_falloff) / (light_dist * light_dist));
	}
	else
		spot_color = vec3(0.0);

	return spot_color;
}

mediump vec3 compute_spot_scatter_light(int index, vec3 world_pos, vec3 camera_pos)
{
	mediump vec3 light_dir;
	mediump vec3 spot_color = compute_spot_color(index, SPOT_DATA(index), world_pos, light_dir);
	float VoL = dot(normalize(camera_pos - world_pos), normalize(SPOT_DATA(index).position - world_pos));
	return spot_color * spot_scatter_phase_function(VoL);
}

mediump vec3 compute_irradiance_spot_light(int index, PositionalLightInfo spot,
                                           mediump vec3 material_normal,
                                           vec3 world_pos)
{
	mediump vec3 light_dir;
	mediump vec3 spot_color = compute_spot_color(index, spot, world_pos, light_dir);
	mediump vec3 L = light_dir;
	mediump vec3 N = material_normal;
	mediump float NoL = clamp(dot(N, L), 0.0, 1.0);
	return spot_color * NoL * (1.0 / PI);
}

mediump vec3 compute_spot_light(int index, PositionalLightInfo spot,
                                mediump vec3 material_base_color,
                                mediump vec3 material_normal,
                                mediump float material_metallic,
                                mediump float material_roughness,
                                vec3 world_pos, vec3 camera_pos)
{
	mediump vec3 light_dir;
	mediump vec3 spot_color = compute_spot_color(index, spot, world_pos, light_dir);

#ifdef SPOT_LIGHT_EARLY_OUT
	if (all(equal(spot_color, vec3(0.0))))
		discard;
#else
	if (all(equal(spot_color, vec3(0.0))))
		return spot_color;
#endif

	mediump float roughness = material_roughness * 0.75 + 0.25;

	// Compute directional light.
	mediump vec3 L = light_dir;
	mediump vec3 V = normalize(camera_pos - world_pos);
	mediump vec3 H = normalize(V + L);
	mediump vec3 N = material_normal;

	mediump float NoV = clamp(dot(N, V), 0.001, 1.0);
	mediump float NoL = clamp(dot(N, L), 0.001, 1.0);
	mediump float HoV = clamp(dot(H, V), 0.001, 1.0);
	mediump float LoV = clamp(dot(L, V), 0.001, 1.0);

	mediump vec3 F0 = compute_F0(material_base_color, material_metallic);
	mediump vec3 specular_fresnel = fresnel(F0, HoV);
	mediump vec3 specref = NoL * cook_torrance_specular(N, H, NoL, NoV, specular_fresnel, roughness);
	mediump vec3 diffref = NoL * (1.0 - specular_fresnel) * (1.0 / PI);

	mediump vec3 reflected_light = specref;
	mediump vec3 diffuse_light = diffref * material_base_color * (1.0 - material_metallic);
	return spot_color * (reflected_light + diffuse_light);
}

#endif
