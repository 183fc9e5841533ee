/*
 * Copyright LWJGL. All rights reserved.
 * License terms: http://lwjgl.org/license.php
 */
#version 430 core

#define NO_AXIS uint(-1u)
#define NO_NODE uint(-1u)
#define SPLIT_POS(v) (v & 0x3FFFFFFFu)
#define SPLIT_AXIS(v) (v >> 30u & 3u)
#define BYTE_MASK 0xFFu
#define MAX_DESCEND 200u
#define MAX_ROPES 100u
#define SKY_COLOR vec3(0.96, 0.98, 1.0)

#define SIDE_Y_NEG 2u
#define SIDE_Z_NEG 4u

layout(binding = 0, rgba8) writeonly uniform image2D framebufferImage;
uniform vec3 cam[5];
uniform ivec2 off = ivec2(0,0), cbwidth = ivec2(1,1);
uniform int scale = 1;
uniform uint startNodeIdx = 0u;

/*
 * 2 ints.
 */
struct node {
  uvec2 rightOrLeaf_SplitAxisSplitPos;
};
layout(std430, binding = 0) readonly restrict buffer Nodes {
  node[] nodes;
};

/*
 * 2 ints.
 */
struct nodegeom {
  uvec2 min_max;
};
layout(std430, binding = 1) readonly restrict buffer NodeGeoms {
  nodegeom[] nodegeoms;
};

/*
 * 8 ints.
 */
struct leafnode {
  uvec4[2] uv;
};
layout(std430, binding = 2) readonly restrict buffer LeafNodes {
  leafnode[] leafnodes;
};

/*
 * 2 ints.
 */
struct voxel {
  uvec2 positionAndPalette_extent;
};
layout(std430, binding = 3) readonly restrict buffer Voxels {
  voxel[] voxels;
};

uvec3 unpack8(uint v) {
  return uvec3(v & BYTE_MASK, v >> 8u & BYTE_MASK, v >> 16u & BYTE_MASK);
}
bool intersectVoxel(in vec3 origin, in vec3 invdir, in vec3 bmin, in vec3 bmax,
                    inout float t) {
  const bvec3 lt = lessThan(invdir, vec3(0.0));
  const vec3 m1 = (bmin - origin) * invdir, m2 = (bmax - origin) * invdir;
  const vec3 tmin = mix(m1, m2, lt), tmax = mix(m2, m1, lt);
  const float mint = max(max(tmin.x, tmin.y), tmin.z);
  const float maxt = min(min(tmax.x, tmax.y), tmax.z);
  if (mint < t && mint >= 0.0 && mint < maxt) {
    t = mint;
    return true;
  } else {
    return false;
  }
}

bool intersectVoxels(in vec3 origin, in vec3 invdir, uint firstVoxel,
                     uint numVoxels, inout float t, out uint vindex) {
  bool hit = false;
  for (uint i = 0; i < numVoxels; i++) {
    voxel v = voxels[i + firstVoxel];
    vec3 vp = vec3(unpack8(v.positionAndPalette_extent.x))*scale;
    vec3 ve = vec3(unpack8(v.positionAndPalette_extent.y))*scale;
    if (intersectVoxel(origin, invdir, vp, vp + vec3(scale) + ve, t)) {
      hit = true;
      vindex = i + firstVoxel;
    }
  }
  return hit;
}

float exitSide(in vec3 origin, in vec3 invdir,
               in uvec3 boxMin, in uvec3 boxMax,
               out uint exitSide) {
  bvec3 lt = lessThan(invdir, vec3(0.0));
  vec3 tmax = (mix(vec3(boxMax)+vec3(1.0), vec3(boxMin), lt)*scale - origin) * invdir;
  ivec3 signs = ivec3(lt);
  vec2 vals;
  vals = mix(vec2(tmax.y, SIDE_Y_NEG + signs.y), vec2(tmax.x, signs.x), tmax.y > tmax.x);
  vals = mix(vec2(tmax.z, SIDE_Z_NEG + signs.z), vals, tmax.z > vals.x);
  exitSide = uint(vals.y);
  return vals.x;
}

vec2 intersectBox(in vec3 origin, in vec3 invdir, in uvec3 bmin, in uvec3 bmax) {
  bvec3 lt = lessThan(invdir, vec3(0.0));
  vec3 m1 = (vec3(bmin)*scale - origin) * invdir, m2 = ((vec3(bmax) + vec3(1.0))*scale - origin) * invdir;
  vec3 tmin = mix(m1, m2, lt), tmax = mix(m2, m1, lt);
  return vec2(max(max(tmin.x, tmin.y), tmin.z), min(min(tmax.x, tmax.y), tmax.z));
}

struct scenehitinfo {
  float t;
  uint vindex;
  uint descends, ropes;
};
#define rope(uv, r) ((uv)[((r)+2u)>>2u][((r)+2u)&3u])
bool intersectScene(in uint nodeIdx, in vec3 origin, in vec3 dir,
                    in vec3 invdir, out scenehitinfo shinfo) {
  node n = nodes[nodeIdx];
  vec3 o = origin;
  nodegeom ng = nodegeoms[nodeIdx];
  uvec3 nmin = unpack8(ng.min_max.x), nmax = unpack8(ng.min_max.y);
  vec2 lambda = intersectBox(o, invdir, nmin, nmax);
  if (lambda.y < 0.0 || lambda.x > lambda.y)
    return false;
  lambda.x = max(lambda.x, 0.0);
  shinfo.descends = 0u;
  shinfo.ropes = 0u;
  shinfo.t = 1.0/0.0;
  while (true) {
    vec3 pEntry = dir * lambda.x + o;
    while (n.rightOrLeaf_SplitAxisSplitPos.y != NO_AXIS) {
      if (float(SPLIT_POS(n.rightOrLeaf_SplitAxisSplitPos.y))*scale <= pEntry[SPLIT_AXIS(n.rightOrLeaf_SplitAxisSplitPos.y)]) {
        nodeIdx = n.rightOrLeaf_SplitAxisSplitPos.x;
        nmin[SPLIT_AXIS(n.rightOrLeaf_SplitAxisSplitPos.y)] = SPLIT_POS(n.rightOrLeaf_SplitAxisSplitPos.y);
      } else {
        nodeIdx = nodeIdx + 1u;
        nmax[SPLIT_AXIS(n.rightOrLeaf_SplitAxisSplitPos.y)] = SPLIT_POS(n.rightOrLeaf_SplitAxisSplitPos.y) - 1u;
      }
      n = nodes[nodeIdx];
      if (shinfo.descends++ > MAX_DESCEND)
        return false;
    }
    leafnode ln = leafnodes[n.rightOrLeaf_SplitAxisSplitPos.x];
    if (intersectVoxels(o, invdir, ln.uv[0].x, ln.uv[0].y, shinfo.t, shinfo.vindex))
      return true;
    uint exit;
    lambda.x = exitSide(o, invdir, nmin, nmax, exit);
    nodeIdx = rope(ln.uv, exit);
    if (nodeIdx == NO_NODE || shinfo.ropes++ > MAX_ROPES)
      break;
    n = nodes[nodeIdx];
    ng = nodegeoms[nodeIdx];
    nmin = unpack8(ng.min_max.x);
    nmax = unpack8(ng.min_max.y);
    o = origin;
  }
  return false;
}

layout (local_size_x = 8, local_size_y = 8) in;
void main(void) {
  ivec2 pix = ivec2(gl_GlobalInvocationID.xy) * cbwidth + off;
  ivec2 size = imageSize(framebufferImage);
  if (any(greaterThanEqual(pix, size)))
    return;
  vec2 p = (vec2(pix) + vec2(0.5)) / vec2(size);
  vec3 dir = normalize(mix(mix(cam[1], cam[2], p.y), mix(cam[3], cam[4], p.y), p.x));
  vec3 acc = vec3(0.0);
  vec3 att = vec3(1.0);
  scenehitinfo shinfo;
  if (intersectScene(startNodeIdx, cam[0], dir, 1.0/dir, shinfo)) {
    acc += 3.2 * vec3(float(shinfo.ropes) * 1.4E-2, float(shinfo.descends) * 4E-3, 0.0);
  } else {
    acc += SKY_COLOR;
  }
  imageStore(framebufferImage, pix, vec4(acc, 1.0));
}
