#version 120

void main (void)  
{  
   gl_FragColor = gl_Color;    
}
