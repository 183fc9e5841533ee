#version 460
#extension GL_EXT_ray_query : enable
// An acceleration structure: WebGPU has no ray tracing (E0315).
layout(set = 0, binding = 1) uniform accelerationStructureEXT scene;
layout(location = 0) in vec3 position;
layout(location = 0) out vec4 color;
void main() {
    rayQueryEXT query;
    rayQueryInitializeEXT(query, scene, gl_RayFlagsTerminateOnFirstHitEXT, 0xFF, position, 0.01, vec3(0.0, 1.0, 0.0), 100.0);
    rayQueryProceedEXT(query);
    color = vec4(rayQueryGetIntersectionTypeEXT(query, true) == gl_RayQueryCommittedIntersectionNoneEXT ? 1.0 : 0.2);
}
