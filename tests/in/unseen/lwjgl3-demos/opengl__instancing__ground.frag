/*
 * Copyright LWJGL. All rights reserved.
 * License terms: https://www.lwjgl.org/license
 */
#version 110

void main(void) {
  gl_FragColor = vec4(0.2, 0.2, 0.13, 1.0);
}
