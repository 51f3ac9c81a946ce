/* pixels_transfer: pixel transfer outside glDrawPixels and the shading of pixel rectangles.
 * glReadPixels with RGBA scale and bias, colour maps, depth scale and bias, stencil offset and
 * S_TO_S (values written to the query file); glTexImage2D and glTexSubImage2D with scale, bias
 * and colour maps, and a COLOR_INDEX image through the I_TO_* maps; glDrawPixels fragments
 * textured with the raster texture coordinates, alpha-tested, through logic op and colour mask;
 * a bitmap. The raster position is set with glRasterPos.
 * Not drawn here, where Mesa 22 departs from the spec or from itself: glCopyTexImage with a
 * transfer (llvmpipe and softpipe differ), fog and colour sum on pixel rectangles and bitmaps
 * (Mesa applies neither; glDrawPixels with fog crashes llvmpipe).
 * OpenGL 1.5 sections 3.6.5, 3.8.1, 4.3.2, 3.6.4 and 3.7. */
#include "common.h"

static void quad_tex(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(x0, y0);
    glTexCoord2f(1, 0);
    glVertex2f(x1, y0);
    glTexCoord2f(1, 1);
    glVertex2f(x1, y1);
    glTexCoord2f(0, 1);
    glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    static GLubyte img[16 * 16 * 4], sub[8 * 8 * 4], ci[16 * 16];
    GLubyte rd[4 * 4 * 4], st[4];
    GLushort dz[4];
    GLfloat map4[4] = {0.1f, 0.4f, 0.7f, 1.0f}, map2[2] = {1.0f, 0.25f};
    GLfloat ir[4] = {0, 0.3f, 0.6f, 1}, ia[4] = {1, 1, 0.5f, 1};
    GLuint s2s[4] = {7, 9, 11, 13};
    GLuint tex;
    GLubyte bits[32];
    int x, y, i;
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            GLubyte *p = img + (y * 16 + x) * 4;
            p[0] = (GLubyte)(x * 16);
            p[1] = (GLubyte)(y * 16);
            p[2] = (GLubyte)((x + y) * 8);
            p[3] = (GLubyte)(255 - x * 8);
            ci[y * 16 + x] = (GLubyte)(x / 4 + y);
        }
    for (i = 0; i < 8 * 8 * 4; i++)
        sub[i] = (GLubyte)(i * 7);
    for (i = 0; i < 32; i++)
        bits[i] = (GLubyte)(0x5a ^ (i * 13));
    tc_begin(argc, argv);
    tc_ortho_pixels();
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* something to read back */
    glRasterPos2i(0, 0);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);

    /* glReadPixels with scale and bias, then with colour maps */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.3f);
    glPixelTransferf(GL_ALPHA_SCALE, -1);
    glPixelTransferf(GL_ALPHA_BIAS, 1);
    glReadPixels(4, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, rd);
    q_printf("read scale bias: %d %d %d %d  %d %d %d %d", rd[0], rd[1], rd[2], rd[3], rd[4], rd[5],
             rd[6], rd[7]);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_ALPHA_BIAS, 0);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, map4);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, map2);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 4, map4);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, map2);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glReadPixels(1, 9, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, rd);
    q_printf("read mapped: %d %d %d %d  %d %d %d %d", rd[0], rd[1], rd[2], rd[3], rd[12], rd[13],
             rd[14], rd[15]);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);

    /* depth and stencil reads */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 3, 0xff);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColor3f(0.3f, 0.3f, 0.3f);
    tc_quad(0, 20, 8, 28, 0.5f); /* window z 0.25 */
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glPixelTransferf(GL_DEPTH_SCALE, 2);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
    glReadPixels(2, 22, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, dz);
    q_printf("read depth scaled: %u %u", dz[0], dz[1]);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 2);
    glReadPixels(2, 22, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    q_printf("read stencil offset: %u %u", st[0], st[1]);
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, s2s);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(2, 22, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    q_printf("read stencil mapped: %u %u", st[0], st[1]);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_OFFSET, 0);

    /* textures: transfer at glTexImage and glTexSubImage */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glPixelTransferf(GL_BLUE_SCALE, 0.25f);
    glPixelTransferf(GL_RED_BIAS, 0.5f);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelTransferf(GL_BLUE_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, sub);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    quad_tex(30, 0, 94, 64);
    /* COLOR_INDEX texture through the I_TO_* maps */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, map4);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, ia);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci);
    quad_tex(100, 0, 164, 64);
    glDisable(GL_TEXTURE_2D);
    /* alpha test on the pixels' alpha */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glRasterPos2i(160, 80);
    glPixelZoom(2, 2);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glDisable(GL_ALPHA_TEST);
    /* logic op and colour mask */
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glRasterPos2i(10, 120);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glRasterPos2i(14, 124);
    glCopyPixels(10, 120, 16, 16, GL_COLOR);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_COLOR_LOGIC_OP);
    /* glDrawPixels textured by the raster texture coordinates (one texel of the COLOR_INDEX
     * texture, MODULATE), last: a glDrawPixels after it crashes llvmpipe. Not a textured
     * glBitmap: Mesa samples its texture across the bitmap, not at the raster coordinates. */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexCoord2f(0.3f, 0.8f);
    glRasterPos2i(10, 80);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_TEXTURE_2D);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(40, 80);
    glBitmap(16, 16, 0, 0, 0, 0, bits);
    return tc_end();
}
