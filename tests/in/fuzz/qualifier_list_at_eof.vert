#versi�n 150
in vec4 p;patch
void  p;patch
voi,main() 0.6   glal