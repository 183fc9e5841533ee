#version 450
layout(location = 0) in vec4 position;
layout(location = 0) out vec4 spread;
const float gain = 2.0;
vec3 grey(float v) { return vec3( v) ; }
void main() {
    float k = position.x, w = position.w;
    int n = 3;
    uint u = 2u;
    bool on = position.y > 0.0;
    vec4 s = vec4(k,vec2( w) , k) +vec4( gain) ;
    {
        vec3 k = position.xyz;
        s.xyz += k.xxx;
    }
    for (float t = 0.0; t < 2.0; t += 1.0) {
        s.xy +=vec2( t) ;
    }
    ivec2 ni =ivec2( n) ;
    uvec3 ui =uvec3( u) ;
    bvec2 b =bvec2( on) ;
    spread = s + vec4(grey(k), float(ni.y)) + vec4(ui, 0.0) + vec4(b, b);
    gl_Position = position;
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
