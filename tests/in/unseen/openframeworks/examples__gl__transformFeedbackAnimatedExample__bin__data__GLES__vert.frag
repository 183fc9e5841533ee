#version 300 es

precision lowp float;

void main(){

}
