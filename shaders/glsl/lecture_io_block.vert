#version 150
// The lecture's vertex shader with its colour passed in an interface block, as GLSL 150 and
// later shaders often write it; it must draw exactly the lecture's frame.

in vec4 vPosition;
in vec3 vNormal;
out Shading {
    vec4 color; //vertex shade
} vs_out;

// light and material properties
uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform mat4 ModelView;
uniform mat4 Projection;
uniform vec4 LightPosition;
uniform float Shininess;

void main( )
{
    // Transform vertex position into eye coordinates
    vec3 pos = (ModelView * vPosition).xyz;

    vec3 L = normalize( LightPosition.xyz - pos );
    vec3 E = normalize( -pos );
    vec3 H = normalize( L + E ); // halfway Vector

    // Transform vertex normal into eye coordinates
    vec3 N = normalize( ModelView*vec4(vNormal, 0.0) ).xyz;

    // Compute terms in the illumination equation
    vec4 ambient = AmbientProduct;

    float cos_theta = max( dot(L, N), 0.0 );
    vec4 diffuse = cos_theta * DiffuseProduct;

    float cos_phi = pow( max(dot(N, H), 0.0), Shininess );
    vec4 specular = cos_phi * SpecularProduct;

    if( dot(L, N) < 0.0 ) specular = vec4(0.0, 0.0, 0.0, 1.0);

    gl_Position = Projection * ModelView * vPosition;

    vs_out.color = ambient + diffuse + specular;
    vs_out.color.a = 1.0;
}
