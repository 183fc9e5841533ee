#version 450
#extension GL_EXT_nonuniform_qualifier : require
// GL_EXT_nonuniform_qualifier marks an index into an array of descriptors that may differ
// between invocations: the constructor `nonuniformEXT(i)` is its argument, the qualifier
// qualifies nothing glint writes (each element is a binding of its own, chosen by the index).
layout (set = 0, binding = 0) uniform sampler2D textures[4];
layout (set = 0, binding = 4) uniform texture2D images[2];
layout (set = 0, binding = 6) uniform sampler linear;
layout (location = 0) flat in int inIndex;
layout (location = 1) in vec2 inUV;
layout (location = 0) out vec4 outColor;
void main() {
    nonuniformEXT int i = inIndex & 3;
    outColor = texture(textures[nonuniformEXT(i)], inUV)
        + texture(sampler2D(images[nonuniformEXT(inIndex & 1)], linear), inUV);
}
