OF_GLSL_SHADER_HEADER

void main(){

}
