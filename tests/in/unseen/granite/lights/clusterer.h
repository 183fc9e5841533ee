#ifndef CLUSTERER_H_
#define CLUSTERER_H_

#extension GL_EXT_nonuniform_qualifier : require
#extension GL_EXT_samplerless_texture_functions : require

#include "../inc/subgroup_extensions.h"
#include "clusterer_data.h"

#include "clusterer_bindless.h"

#endif
