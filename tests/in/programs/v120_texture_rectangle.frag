#version 120
// Video and post-processing code of the GL 2 era: rectangle textures in texel coordinates,
// and a 1D shadow map, through the legacy functions.
#extension GL_ARB_texture_rectangle : enable
uniform sampler2DRect frame;
uniform sampler2DRectShadow depthRect;
uniform sampler1DShadow ramp;
varying vec2 texel;
varying vec3 shadowCoord;
void main() {
    vec4 c = texture2DRect(frame, texel) + texture2DRectProj(frame, vec3(texel, 1.0));
    vec4 s = shadow2DRect(depthRect, vec3(texel, shadowCoord.z)) * shadow1D(ramp, shadowCoord);
    gl_FragColor = c * s;
}
