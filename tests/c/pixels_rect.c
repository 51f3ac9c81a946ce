/* pixels_rect: glDrawPixels of colour formats and types (RGBA, RGB float, BGRA, 5-6-5,
 * LUMINANCE_ALPHA, ALPHA, COLOR_INDEX through the I_TO_* maps, a COLOR_INDEX bitmap) with pixel
 * zoom (fractional and negative) and blending; pixel transfer scale, bias and MAP_COLOR;
 * glCopyPixels of overlapping rectangles, zoomed, and of depth and stencil; glBitmap with
 * LSB_FIRST and origins; DEPTH_COMPONENT and STENCIL_INDEX glDrawPixels revealed by depth and
 * stencil tests; the glGet values and glGetPixelMap; the errors. The raster position is moved
 * with glBitmap(0, 0, ..., NULL) from its initial (0, 0). Zoom factors avoid pixel centres on
 * group boundaries (where llvmpipe and softpipe differ). Not drawn here: index shift/offset
 * and depth scale/bias in glDrawPixels, which Mesa's gallium drawing ignores (luz applies them,
 * as section 3.6.5 says), and colour maps of one entry (Mesa's differ between drivers).
 * OpenGL 1.5 sections 3.6.3 to 3.6.5, 3.7, 4.3.3, tables 6.17 and 6.18. */
#include "common.h"

static float cur_x, cur_y;

static void move_to(float x, float y)
{
    glBitmap(0, 0, 0, 0, x - cur_x, y - cur_y, NULL);
    cur_x = x;
    cur_y = y;
}

int main(int argc, char **argv)
{
    static GLubyte img[24 * 20 * 4], la[24 * 20 * 2], ci[16 * 16];
    static GLfloat rgbf[12 * 10 * 3], depth[40 * 30];
    static GLushort c565[16 * 16];
    static GLubyte stencil[40 * 30];
    GLubyte bits[8 * 16], cibits[4 * 16];
    GLfloat map[4] = {1, 0.2f, 0.6f, 0}, ir[8], ig[8], ib[8], got[8];
    GLushort gotus[4];
    GLuint gotui[4];
    int x, y;
    for (y = 0; y < 20; y++)
        for (x = 0; x < 24; x++) {
            GLubyte *p = img + (y * 24 + x) * 4;
            p[0] = (GLubyte)(x * 10);
            p[1] = (GLubyte)(y * 12);
            p[2] = (GLubyte)((x ^ y) & 1 ? 200 : 50);
            p[3] = (GLubyte)(x * 11);
            la[(y * 24 + x) * 2] = (GLubyte)((x + y) * 6);
            la[(y * 24 + x) * 2 + 1] = (GLubyte)(255 - y * 12);
        }
    for (y = 0; y < 10; y++)
        for (x = 0; x < 12; x++) {
            rgbf[(y * 12 + x) * 3] = x / 11.0f;
            rgbf[(y * 12 + x) * 3 + 1] = 1.5f - y / 9.0f; /* above 1: clamped */
            rgbf[(y * 12 + x) * 3 + 2] = 0.3f;
        }
    for (y = 0; y < 16; y++)
        for (x = 0; x < 16; x++) {
            c565[y * 16 + x] = (GLushort)((x * 2) << 11 | (y * 4) << 5 | (x + y));
            ci[y * 16 + x] = (GLubyte)(x + y * 3);
        }
    for (y = 0; y < 30; y++)
        for (x = 0; x < 40; x++) {
            depth[y * 40 + x] = x / 40.0f;
            stencil[y * 40 + x] = (GLubyte)((x / 8 + y / 6) & 3);
        }
    for (y = 0; y < 16; y++)
        for (x = 0; x < 8; x++)
            bits[y * 8 + x] = (GLubyte)(((y * 8 + x) * 37) ^ (y & 1 ? 0xa5 : 0x3c));
    for (x = 0; x < 4 * 16; x++)
        cibits[x] = (GLubyte)(x * 29 + 7);
    for (x = 0; x < 8; x++) {
        ir[x] = x / 7.0f;
        ig[x] = (x & 1) ? 1.0f : 0.25f;
        ib[x] = 1.0f - x / 7.0f;
    }
    tc_begin(argc, argv);
    tc_ortho_pixels();
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* colour formats */
    move_to(4, 4);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    move_to(32, 4);
    glDrawPixels(12, 10, GL_RGB, GL_FLOAT, rgbf);
    move_to(48, 4);
    glDrawPixels(24, 20, GL_BGRA, GL_UNSIGNED_BYTE, img);
    move_to(76, 4);
    glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, c565);
    move_to(96, 4);
    glDrawPixels(24, 20, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
    move_to(124, 4);
    glDrawPixels(24, 20, GL_ALPHA, GL_UNSIGNED_BYTE, img);
    move_to(152, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glDrawPixels(24, 20, GL_GREEN, GL_UNSIGNED_BYTE, la);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* colour indices through the I_TO_* maps, with a shift and an offset */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 8, ib);
    move_to(180, 4);
    glDrawPixels(16, 16, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci);
    glPixelZoom(1.2f, 0.6f);
    move_to(200, 4);
    glDrawPixels(16, 16, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci);
    glPixelZoom(1, 1);
    move_to(220, 4);
    glDrawPixels(32, 16, GL_COLOR_INDEX, GL_BITMAP, cibits);

    /* zoom, blending */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPixelZoom(2, 1.4f);
    move_to(4, 30);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glDisable(GL_BLEND);
    glPixelZoom(-1, -2);
    move_to(84, 70);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(0.6f, 0.8f);
    move_to(90, 30);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(3, 3);
    move_to(110, 30);
    glDrawPixels(12, 10, GL_RGB, GL_FLOAT, rgbf);
    glPixelZoom(1, 1);

    /* transfer: scale and bias, then a colour map */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_ALPHA_SCALE, 0);
    glPixelTransferf(GL_ALPHA_BIAS, 1);
    move_to(150, 30);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_float("red scale", GL_RED_SCALE, 1);
    q_float("green bias", GL_GREEN_BIAS, 1);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, map);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 8, ig);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 8, ib);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 8, ir);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    move_to(180, 30);
    glDrawPixels(24, 20, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_int("map color", GL_MAP_COLOR, 1);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_ALPHA_BIAS, 0);

    /* copies: overlapping (right and up by a few pixels), zoomed, and a scaled copy */
    move_to(10, 8);
    glCopyPixels(4, 4, 40, 20, GL_COLOR);
    glPixelZoom(1.4f, -1);
    move_to(200, 110);
    glCopyPixels(4, 4, 30, 20, GL_COLOR);
    glPixelZoom(1, 1);
    glPixelTransferf(GL_BLUE_SCALE, 0.5f);
    move_to(230, 60);
    glCopyPixels(4, 4, 20, 20, GL_COLOR);
    glPixelTransferf(GL_BLUE_SCALE, 1);
    /* a source partly outside the window */
    move_to(236, 90);
    glCopyPixels(-5, 240, 20, 30, GL_COLOR);

    /* bitmaps */
    glColor3f(1, 1, 0);
    move_to(10, 100);
    glBitmap(64, 16, 0, 0, 70, 0, bits);
    cur_x += 70;
    glBitmap(64, 16, 3.5f, 2, 0, -20, bits);
    cur_y -= 20;
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    move_to(150.5f, 100.25f);
    glBitmap(40, 16, 0, 0, 0, 0, bits);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 64);
    move_to(10, 120);
    glBitmap(30, 8, 0, 0, 0, 0, bits);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);

    /* depth written by DrawPixels (depth test ALWAYS), then a quad at z 0.5 with LESS:
     * it shows where the drawn depth is behind it */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0, 0.5f, 1);
    move_to(10, 140);
    glDrawPixels(40, 30, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glPixelZoom(1.4f, 1);
    move_to(60, 140);
    glDrawPixels(40, 30, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glPixelZoom(1, 1);
    move_to(130, 140);
    glCopyPixels(10, 140, 40, 30, GL_DEPTH);
    glDepthFunc(GL_LESS);
    glColor3f(1, 0, 0.5f);
    tc_quad(5, 135, 180, 175, 0);
    glDisable(GL_DEPTH_TEST);

    /* stencil written by DrawPixels with a write mask, copied, then revealed */
    glStencilMask(0x3);
    move_to(10, 180);
    glDrawPixels(40, 30, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glEnable(GL_SCISSOR_TEST);
    glScissor(60, 180, 30, 30);
    move_to(60, 180);
    glDrawPixels(40, 30, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    glDisable(GL_SCISSOR_TEST);
    move_to(110, 180);
    glCopyPixels(10, 180, 40, 30, GL_STENCIL);
    glStencilMask(0xff);
    glEnable(GL_STENCIL_TEST);
    for (x = 0; x < 4; x++) {
        glStencilFunc(GL_EQUAL, x, 0xff);
        glColor3f(x & 1 ? 1.0f : 0.2f, x & 2 ? 1.0f : 0.3f, 0.6f);
        tc_quad(5, 175, 160, 215, 0);
    }
    glDisable(GL_STENCIL_TEST);

    /* a display list keeps the image as unpacked at compile time */
    glNewList(1, GL_COMPILE);
    glPixelZoom(2, 2);
    glDrawPixels(12, 10, GL_RGB, GL_FLOAT, rgbf);
    glPixelZoom(1, 1);
    glEndList();
    rgbf[0] = 1;
    rgbf[1] = 0;
    move_to(170, 180);
    glCallList(1);
    q_float("zoom x after list", GL_ZOOM_X, 1);

    /* queries */
    glPixelZoom(-2.5f, 0.25f);
    q_float("zoom x", GL_ZOOM_X, 1);
    q_float("zoom y", GL_ZOOM_Y, 1);
    glPixelZoom(1, 1);
    q_int("i to r size", GL_PIXEL_MAP_I_TO_R_SIZE, 1);
    q_int("r to r size", GL_PIXEL_MAP_R_TO_R_SIZE, 1);
    q_int("s to s size", GL_PIXEL_MAP_S_TO_S_SIZE, 1);
    q_int("max pixel map table", GL_MAX_PIXEL_MAP_TABLE, 1);
    q_int("index shift", GL_INDEX_SHIFT, 1);
    q_float("depth scale", GL_DEPTH_SCALE, 1);
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_G, got);
    q_floats("i to g", got, 8);
    glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, gotus);
    q_printf("r to r usv: %u %u %u %u", gotus[0], gotus[1], gotus[2], gotus[3]);
    glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, gotui);
    q_printf("r to r uiv: %u %u %u %u", gotui[0], gotui[1], gotui[2], gotui[3]);
    {
        GLuint sv[2] = {5, 300};
        GLushort uv[2] = {65535, 0};
        glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, sv);
        glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, got);
        q_floats("s to s", got, 2);
        glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 2, uv);
        glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, got);
        q_floats("a to a", got, 2);
    }
    glPixelTransferf(GL_INDEX_SHIFT, 2.7f);
    q_int("index shift from 2.7", GL_INDEX_SHIFT, 1);
    glPixelTransferf(GL_INDEX_SHIFT, 0);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelZoom(3, 4);
    glPixelTransferf(GL_RED_BIAS, 0.5f);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, map);
    glPopAttrib();
    q_float("zoom after pop", GL_ZOOM_X, 1);
    q_float("red bias after pop", GL_RED_BIAS, 1);
    q_int("g to g size after pop", GL_PIXEL_MAP_G_TO_G_SIZE, 1);

    /* errors */
    glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_err("glDrawPixels width -1");
    glDrawPixels(2, 2, GL_RGBA, GL_BITMAP, img);
    q_err("glDrawPixels RGBA bitmap");
    glDrawPixels(2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, img);
    q_err("glDrawPixels RGB 4444");
    glDrawPixels(2, 2, GL_RED, GL_RED, img);
    q_err("glDrawPixels bad type");
    glCopyPixels(0, 0, -1, 2, GL_COLOR);
    q_err("glCopyPixels height -1");
    glCopyPixels(0, 0, 1, 2, GL_RGBA);
    q_err("glCopyPixels bad type");
    glBitmap(-1, 2, 0, 0, 0, 0, bits);
    q_err("glBitmap width -1");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, map);
    q_err("pixel map size 3 (not a power of two)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, map);
    q_err("pixel map size 0");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, map);
    q_err("pixel map size 257");
    glPixelMapfv(GL_RGBA, 2, map);
    q_err("pixel map bad map");
    glPixelTransferf(GL_RGBA, 1);
    q_err("pixel transfer bad name");
    glGetPixelMapfv(GL_RGBA, got);
    q_err("get pixel map bad map");
    glBegin(GL_POINTS);
    glPixelZoom(2, 2);
    glEnd();
    q_err("pixel zoom in begin/end");
    q_float("zoom x unchanged", GL_ZOOM_X, 1);
    return tc_end();
}
