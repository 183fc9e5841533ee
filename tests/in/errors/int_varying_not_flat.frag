#version 130
in int material;
out vec4 o;
void main() { o = vec4(material); }
