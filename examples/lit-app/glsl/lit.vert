#version 120
// A course-style vertex shader: attributes in, varyings out, loose uniforms.
attribute vec3 aPosition;
attribute vec3 aNormal;
attribute vec2 aUV;
uniform mat4 uMVP;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
varying vec3 vWorld;
varying vec3 vNormal;
varying vec2 vUV;
void main()
{
    vWorld = (uModel * vec4(aPosition, 1.0)).xyz;
    vNormal = uNormalMatrix * aNormal;
    vUV = aUV;
    gl_Position = uMVP * vec4(aPosition, 1.0);
}
