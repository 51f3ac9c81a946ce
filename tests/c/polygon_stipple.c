/* polygon_stipple: GL_POLYGON_STIPPLE with a 32x32 pattern over a smooth quad and a triangle, the
 * pattern anchored to window coordinates; glGetPolygonStipple reads it back (pack state default).
 * The pattern is then given again under a non-default unpack state (row length, skips,
 * alignment, LSB first; a row length of 8 whose rows share bytes) and read back: glPolygonStipple
 * unpacks as glDrawPixels does a 32 x 32 COLOR_INDEX / BITMAP image.
 * OpenGL 1.5 section 3.5.2 (stipple), 3.6.4 (unpacking), 6.1.5. */
#include "common.h"

int main(int argc, char **argv)
{
    GLubyte pattern[128], back[128];
    unsigned sum = 0;
    int i;
    for (i = 0; i < 128; i++)
        pattern[i] = (GLubyte)((i * 37) ^ (i / 4 % 2 ? 0xf0 : 0x0f));
    tc_begin(argc, argv);
    tc_ortho_pixels();
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(pattern);
    glBegin(GL_QUADS); /* colours affine in (x, y), so that the quad's split cannot show */
    glColor3f(0.5f, 0.2f, 0.2f);
    glVertex2f(10, 10);
    glColor3f(0.9f, 0.2f, 0.6f);
    glVertex2f(150, 10);
    glColor3f(0.5f, 0.9f, 0.7f);
    glVertex2f(150, 150);
    glColor3f(0.1f, 0.9f, 0.3f);
    glVertex2f(10, 150);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(100, 120);
    glVertex2f(250, 130);
    glVertex2f(170, 250);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 250);
    glVertex2f(60, 170);
    glVertex2f(90, 240);
    glEnd();
    memset(back, 0, sizeof back);
    glGetPolygonStipple(back);
    for (i = 0; i < 128; i++)
        sum = sum * 31 + back[i];
    q_printf("stipple read back equal: %d checksum %u", memcmp(pattern, back, 128) == 0, sum);
    q_enabled("polygon stipple", GL_POLYGON_STIPPLE);
    {
        static GLubyte src[1024];
        static const GLint stores[2][5] = {{40, 2, 3, 2, GL_TRUE}, {8, 1, 5, 1, GL_FALSE}};
        int k;
        for (i = 0; i < 1024; i++)
            src[i] = (GLubyte)(i * 73 + (i >> 3));
        for (k = 0; k < 2; k++) {
            glPixelStorei(GL_UNPACK_ROW_LENGTH, stores[k][0]);
            glPixelStorei(GL_UNPACK_SKIP_ROWS, stores[k][1]);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, stores[k][2]);
            glPixelStorei(GL_UNPACK_ALIGNMENT, stores[k][3]);
            glPixelStorei(GL_UNPACK_LSB_FIRST, stores[k][4]);
            glPolygonStipple(src);
            glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
            glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
            memset(back, 0, sizeof back);
            glGetPolygonStipple(back);
            for (sum = 0, i = 0; i < 128; i++)
                sum = sum * 31 + back[i];
            q_printf("stipple under unpack store %d: checksum %u", k, sum);
        }
    }
    return tc_end();
}
