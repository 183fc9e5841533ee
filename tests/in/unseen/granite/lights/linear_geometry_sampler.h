#ifndef LINEAR_GEOMETRY_SAMPLER_H_
#define LINEAR_GEOMETRY_SAMPLER_H_

#include "../inc/global_bindings.h"
layout(set = 0, binding = BINDING_GLOBAL_GEOMETRY_SAMPLER) uniform sampler LinearGeometrySampler;

#endif