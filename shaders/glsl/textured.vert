#version 120
// A course-style textured program (attribute, varying, texture2D, gl_FragColor): the GPU test
// draws it with the generated bindings, layouts and stages alone.
attribute vec2 aPosition;
attribute vec2 aUV;
varying vec2 vUV;
uniform vec2 uScale;
void main()
{
    vUV = aUV;
    gl_Position = vec4(aPosition * uScale, 0.0, 1.0);
}
