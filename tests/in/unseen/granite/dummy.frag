#version 450
precision mediump float;

void main()
{
}