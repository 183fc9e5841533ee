#version 310 es

/* Copyright (c) 2015-2017, ARM Limited and Contributors
 *
 * SPDX-License-Identifier: MIT
 *
 * Permission is hereby granted, free of charge,
 * to any person obtaining a copy of this software and associated documentation files (the "Software"),
 * to deal in the Software without restriction, including without limitation the rights to
 * use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the Software,
 * and to permit persons to whom the Software is furnished to do so, subject to the following conditions:
 *
 * The above copyright notice and this permission notice shall be included in all copies or substantial portions of the Software.
 *
 * THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED,
 * INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
 * FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT.
 * IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY,
 * WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
 * OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
 */

precision highp float;

in vec2 v_texel;
out vec4 f_color;

void main()
{
    float u = v_texel.x;
    float v = v_texel.y;

    vec3 color0 = vec3(64.0, 89.0, 82.0) / 255.0;
    vec3 color1 = vec3(156.0, 155.0, 122.0) / 255.0;
    vec3 color2 = vec3(255.0, 151.0, 79.0) / 255.0;

    f_color.rgb = color0;
    f_color.rgb = mix(color0, color1, smoothstep(-0.5, 0.2, v + 0.05*u*u));
    f_color.rgb = mix(f_color.rgb, color2, smoothstep(0.3, 1.5, v + 0.07*u*u*u));

    f_color.a = 1.0;
}
