#version 400 core

out vec4 fragColour;

// Fragment shader section.
void main()
{
    fragColour = vec4(1, 1, 1, 1);
}
