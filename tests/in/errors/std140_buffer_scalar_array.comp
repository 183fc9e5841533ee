#version 450
layout(local_size_x = 1) in;
layout(std140) buffer;
layout(binding = 0) buffer Weights {
    float weights[4];
    uint total;
};
void main() {
    total = uint(weights[1]);
}
