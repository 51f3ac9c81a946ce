/* robust_pixel_rects: pixel rectangles whose zoomed size is absurd but whose visible part is
 * small (issue 12): glBitmap with origins of 1e15 and -FLT_MAX under a scissor box,
 * glCopyPixels and glDrawPixels at a window position of -FLT_MAX or +-1e15 with negative and huge
 * zooms, and a huge zoom from inside the framebuffer that fills the scissor box. Every call gets
 * GL_NO_ERROR and draws only what lands inside the framebuffer and scissor box; the process
 * survives (luz once asked for 34 GB here). The drawn part is compared with Mesa. Not asked: a
 * window position beyond the int range with a zoom that brings groups on screen (Mesa converts
 * the position to an int, which overflows; luz keeps it exact).
 * OpenGL 1.5 sections 3.6.4 (zoom), 3.7 (bitmaps), 4.3.3 (CopyPixels), 2.13 (WindowPos). */
#include "common.h"
#include <float.h>

int main(int argc, char **argv)
{
    static GLubyte bits[1076 * 20], img[16 * 8 * 4];
    int i;
    tc_begin(argc, argv);
    for (i = 0; i < (int)sizeof bits; i++)
        bits[i] = (GLubyte)(i * 37 + (i >> 5));
    for (i = 0; i < 16 * 8; i++) {
        img[i * 4 + 0] = (GLubyte)(i * 2);
        img[i * 4 + 1] = (GLubyte)(255 - i);
        img[i * 4 + 2] = (GLubyte)(i * 7);
        img[i * 4 + 3] = 255;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0);

    /* The reproducer, exactly. */
    glScissor(13, 8, 297, 30);
    glEnable(GL_SCISSOR_TEST);
    glRasterPos2f(0, 0);
    glBitmap(154, 1076, 1e15f, -FLT_MAX, -2, -20, bits);
    q_err("bitmap origin 1e15, -FLT_MAX");
    glWindowPos2f(40, 20);
    glBitmap(154, 1076, -1e15f, FLT_MAX, 0, 0, bits);
    q_err("bitmap origin -1e15, FLT_MAX");
    /* A bitmap that shows: its bottom rows inside the scissor box. */
    glWindowPos2f(20, 10);
    glBitmap(154, 40, 0, 0, 0, 0, bits);
    q_err("bitmap inside");

    /* glCopyPixels to a window position of -FLT_MAX with negative zoom, scissor at large x. */
    glScissor(200, 0, 1000000, 256);
    glWindowPos2f(-FLT_MAX, 100);
    glPixelZoom(-2, -20);
    glCopyPixels(0, 0, 150, 100, GL_COLOR);
    q_err("copy at -FLT_MAX zoom -2 -20");
    glWindowPos2f(100, -FLT_MAX);
    glPixelZoom(-3, -1e30f);
    glCopyPixels(0, 0, 150, 100, GL_COLOR);
    q_err("copy at y -FLT_MAX zoom -3 -1e30");
    glWindowPos2f(1e15f, 1e15f);
    glPixelZoom(-2, -3);
    glCopyPixels(0, 0, 150, 100, GL_COLOR);
    q_err("copy at 1e15 zoom -2 -3");

    /* glDrawPixels the same way. */
    glWindowPos2f(-FLT_MAX, -FLT_MAX);
    glPixelZoom(-2, -20);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_err("draw at -FLT_MAX zoom -2 -20");
    glWindowPos2f(FLT_MAX, 50);
    glPixelZoom(-1e30f, 3);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_err("draw at FLT_MAX zoom -1e30 3");
    /* A huge zoom from inside: the groups fill the scissor box to its edge. The group
     * boundaries are far away, so every pixel belongs to one group without ties. */
    glScissor(210, 150, 30, 40);
    glWindowPos2f(220.25f, 160.25f);
    glPixelZoom(1e30f, 1e30f);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_err("draw zoom 1e30 inside");
    glWindowPos2f(235.25f, 185.25f);
    glPixelZoom(-1e30f, -1e30f);
    glDrawPixels(16, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    q_err("draw zoom -1e30 inside");
    /* Copy with a zoom that is huge in x only, from inside. */
    glScissor(0, 200, 256, 20);
    glWindowPos2f(30.25f, 205.25f);
    glPixelZoom(1e20f, 2);
    glCopyPixels(20, 10, 40, 8, GL_COLOR);
    q_err("copy zoom 1e20 2 inside");

    glDisable(GL_SCISSOR_TEST);
    glPixelZoom(1, 1);
    q_float("raster position", GL_CURRENT_RASTER_POSITION, 2);
    q_int("raster position valid", GL_CURRENT_RASTER_POSITION_VALID, 1);
    return tc_end();
}
