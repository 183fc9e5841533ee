#version 150
#define SQUARE(x) ((x) * (x))
#if SQUARE(
x) > 1
#endif
void main() {}
