/*
 * Copyright LWJGL. All rights reserved.
 * License terms: https://www.lwjgl.org/license
 */
#version 110

void main(void) {
    /* Nothing to do here... we are only rendering depth */
}
