/*
 * Copyright LWJGL. All rights reserved.
 * License terms: https://www.lwjgl.org/license
 */
#version 420 core

layout(location=0) out vec4 color;

void main(void) {
  color = vec4(0.2, 0.4, 0.6, 1.0);
}
