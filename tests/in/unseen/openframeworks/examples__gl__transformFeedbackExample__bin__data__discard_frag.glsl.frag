#version 330

//in vec4 position;
in vec4 v_color;
out vec4 fragColor;

void main(){
	fragColor = v_color;
}