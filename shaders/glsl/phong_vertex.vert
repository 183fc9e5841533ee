#version 150

// Per-vertex lighting with the original Phong model: the reflection vector
// r = 2 (l.n) n - l in place of the lecture's halfway vector.

in vec4 vPosition;
in vec3 vNormal;
out vec4 color;

uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec4 LightPosition;
uniform float Shininess;

void main()
{
    vec3 pos = (ModelView * vPosition).xyz;

    vec3 L = normalize( LightPosition.xyz - pos );
    vec3 E = normalize( -pos );
    vec3 N = normalize( ModelView*vec4(vNormal, 0.0) ).xyz;
    vec3 R = 2.0 * dot(L, N) * N - L; // mirror direction

    vec4 ambient = AmbientProduct;

    float cos_theta = max( dot(L, N), 0.0 );
    vec4 diffuse = cos_theta * DiffuseProduct;

    float cos_phi = pow( max(dot(R, E), 0.0), Shininess );
    vec4 specular = cos_phi * SpecularProduct;

    if( dot(L, N) < 0.0 ) specular = vec4(0.0, 0.0, 0.0, 1.0);

    gl_Position = Projection * ModelView * vPosition;

    color = ambient + diffuse + specular;
    color.a = 1.0;
}
