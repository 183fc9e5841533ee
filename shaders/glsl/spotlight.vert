#version 150

// Per-vertex Blinn-Phong with a spotlight: light only within SpotCutoff radians of
// SpotDirection, attenuated by cos(phi)^SpotExponent.

in vec4 vPosition;
in vec3 vNormal;
out vec4 color;

uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec4 LightPosition;
uniform vec3 SpotDirection;  // eye coordinates
uniform float SpotCutoff;    // radians
uniform float SpotExponent;
uniform float Shininess;

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;

    vec3 L = normalize( LightPosition.xyz - pos );
    vec3 E = normalize( -pos );
    vec3 H = normalize( L + E );
    vec3 N = normalize( ModelView*vec4(vNormal, 0.0) ).xyz;

    float cos_phi_spot = dot(-L, normalize(SpotDirection));
    float spot = 0.0;
    if (cos_phi_spot >= cos(SpotCutoff)) spot = pow(max(cos_phi_spot, 0.0), SpotExponent);

    vec4 ambient = AmbientProduct;
    vec4 diffuse = max( dot(L, N), 0.0 ) * DiffuseProduct;
    vec4 specular = pow( max(dot(N, H), 0.0), Shininess ) * SpecularProduct;
    if( dot(L, N) < 0.0 ) specular = vec4(0.0, 0.0, 0.0, 1.0);

    gl_Position = Projection * ModelView * vPosition;

    color = ambient + spot * (diffuse + specular);
    color.a = 1.0;
}
