#version 150

// Per-fragment Phong: the reflection vector at every fragment.

in vec3 fN;
in vec3 fE;
in vec3 fL;

uniform vec4 AmbientProduct, DiffuseProduct, SpecularProduct;
uniform float Shininess;

void main()
{
    vec3 N = normalize(fN);
    vec3 E = normalize(fE);
    vec3 L = normalize(fL);
    vec3 R = reflect(-L, N);

    vec4 ambient = AmbientProduct;

    float Kd = max( dot(L, N), 0.0 );
    vec4 diffuse = Kd * DiffuseProduct;

    float Ks = pow( max(dot(R, E), 0.0), Shininess );
    vec4 specular = Ks * SpecularProduct;

    if( dot(L, N) < 0.0 ) specular = vec4(0.0, 0.0, 0.0, 1.0);

    gl_FragColor = ambient + diffuse + specular;
    gl_FragColor.a = 1.0;
}
