#version 150
uniform vex4 color;
void main() { gl_Position = color; }
