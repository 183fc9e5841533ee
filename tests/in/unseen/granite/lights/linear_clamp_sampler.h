#ifndef LINEAR_CLAMP_SAMPLER_H_
#define LINEAR_CLAMP_SAMPLER_H_

#include "../inc/global_bindings.h"
layout(set = 0, binding = BINDING_GLOBAL_LINEAR_SAMPLER) uniform sampler LinearClampSampler;

#endif