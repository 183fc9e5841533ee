#version 330 core
int a;
#line 1.5
void main() { }
