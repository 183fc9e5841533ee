#version 110
// OpenGL 2's per-vertex lighting as textbooks wrote it against the fixed-function state:
// a directional light 0 and a point light 1 with attenuation and a spotlight cone, the
// material and the light model, the precomputed light products, fog, and user clipping.
varying vec3 normal;
varying vec3 eyePos;

void main()
{
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    eyePos = eye.xyz;
    normal = normalize(gl_NormalMatrix * gl_Normal);
    vec3 n = normal;

    vec4 color = gl_FrontMaterial.emission + gl_LightModel.ambient * gl_FrontMaterial.ambient;

    // Light 0: directional (w = 0), its half vector given.
    vec3 l0 = normalize(vec3(gl_LightSource[0].position));
    float d0 = max(dot(n, l0), 0.0);
    color += gl_FrontLightProduct[0].ambient + gl_FrontLightProduct[0].diffuse * d0;
    if (d0 > 0.0) {
        float s0 = pow(max(dot(n, normalize(gl_LightSource[0].halfVector.xyz)), 0.0), gl_FrontMaterial.shininess);
        color += gl_FrontLightProduct[0].specular * s0;
    }

    // Light 1: a spotlight at a point, attenuated with distance.
    vec3 toLight = gl_LightSource[1].position.xyz - eye.xyz;
    float dist = length(toLight);
    vec3 l1 = toLight / max(dist, 1e-6);
    float spot = dot(-l1, normalize(gl_LightSource[1].spotDirection));
    float att = 0.0;
    if (spot >= gl_LightSource[1].spotCosCutoff) {
        att = pow(spot, gl_LightSource[1].spotExponent)
            / (gl_LightSource[1].constantAttenuation
               + gl_LightSource[1].linearAttenuation * dist
               + gl_LightSource[1].quadraticAttenuation * dist * dist);
    }
    color += att * gl_LightSource[1].diffuse * gl_FrontMaterial.diffuse * max(dot(n, l1), 0.0);

    gl_FrontColor = color;
    // Two-sided lighting's back material and products share the front's structs.
    gl_BackColor = gl_BackMaterial.diffuse * gl_BackLightProduct[0].diffuse;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    eyePos += (gl_ModelViewMatrixInverse * eye).xyz * 0.0;
    gl_FogFragCoord = abs(eye.z);
    gl_ClipVertex = eye;
    gl_Position = ftransform();
}
