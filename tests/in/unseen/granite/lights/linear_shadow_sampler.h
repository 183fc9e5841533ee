#ifndef LINEAR_SHADOW_SAMPLER_H_
#define LINEAR_SHADOW_SAMPLER_H_

#include "../inc/global_bindings.h"
layout(set = 0, binding = BINDING_GLOBAL_SHADOW_SAMPLER) uniform sampler LinearShadowSampler;

#endif