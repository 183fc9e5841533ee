#version 150

// Uniform initializers become the generated struct's Default.

in vec4 vPosition;

uniform float Shininess = 100.0;
uniform vec3 LightDirection = vec3(0.0, 1.0, 0.0);
uniform vec4 Tint = vec4(1.0);
uniform int Count = 3;
uniform bool Enabled = true;
uniform float NoDefault;

void main()
{
    float on = Enabled ? 1.0 : 0.0;
    gl_Position = vPosition * Shininess * float(Count) * on + vec4(LightDirection, NoDefault) * Tint;
}
