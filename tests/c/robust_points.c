/* robust_points: point sizes from every corner of the state (issue 12), each drawn with
 * GL_NO_ERROR and counted with an occlusion query: POINT_SIZE_MIN above POINT_SIZE_MAX (legal,
 * the minimum wins for small sizes), sizes above the range (glPointSize(1e30) draws 255 x 255),
 * a zero maximum, attenuation with a zero or infinite denominator; then polygon mode POINT
 * over triangles of vertices drawn from garbage (0, -1, INT_MAX, NaN, +-Inf, 1e30, random
 * bits, values in [-1, 1]) with glPointSize(1e30), and the same vertices as GL_POINTS: a
 * triangle with a non-finite vertex draws none of its points (as Mesa), and a vertex at
 * w = 1e30 does not spoil the vertices clipping makes. Samples passed and the image are
 * compared with Mesa; luz's counts equal llvmpipe's exactly. softpipe's polygon-mode counts
 * differ from llvmpipe's by about 0.1% (a row or column of a few points: the two round some
 * points differently), so the runner notes a disagreement on those two lines; the counts are
 * kept because matching Mesa's count is the point of the test (issue 12: luz counted three
 * times Mesa's). OpenGL 1.5 sections 3.3 (points, GL 1.4 point parameters), 3.5.4
 * (polygon mode), 2.12 (clipping), 4.1.6A (occlusion queries). */
#include "common.h"
#include <float.h>
#include <string.h>

static unsigned seed = 12345;
static unsigned rnd(void)
{
    seed = seed * 1103515245u + 12345u;
    return seed >> 8;
}
static float frand(float a, float b)
{
    return a + (b - a) * (float)(rnd() % 100000) / 100000.0f;
}

/* One point at (x, y) in window pixels, its samples recorded under `label`. */
static void point(const char *label, float x, float y, float size, float min, float max,
                  float atten_a, int count)
{
    GLuint q, samples = 0;
    GLfloat atten[3] = {atten_a, 0, 0};
    glPointSize(size);
    glPointParameterf(GL_POINT_SIZE_MIN, min);
    glPointParameterf(GL_POINT_SIZE_MAX, max);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
    glGenQueries(1, &q);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &samples);
    glDeleteQueries(1, &q);
    if (count)
        q_printf("%s: samples %u", label, samples);
    q_err(label);
}

/* glDrawElements of the first n indices inside an occlusion query; records the samples and
 * the error under `label`. */
static void draw_counted(const char *label, GLenum mode, int n, const unsigned *idx)
{
    GLuint q, samples = 0;
    glGenQueries(1, &q);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glDrawElements(mode, n, GL_UNSIGNED_INT, idx);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &samples);
    glDeleteQueries(1, &q);
    q_printf("%s: samples %u", label, samples);
    q_err(label);
}

int main(int argc, char **argv)
{
    enum { NV = 1000, NI = 3000 };
    static float v[NV * 4], col[NV * 3];
    static unsigned idx[NI];
    int i, k;
    tc_begin(argc, argv);
    tc_ortho_pixels();

    /* Sizes: (size, min, max, attenuation a, whether the samples are compared). Positions are
     * pixel centres' neighbours. Only the error is compared for a minimum above 255 (softpipe
     * does not cap at its range, llvmpipe caps at 255 as luz) and for a size of 1e30 under a
     * maximum of FLT_MAX (Mesa's fixed-point setup overflows and draws nothing; luz draws
     * 255 x 255). */
    glColor3f(1, 1, 1);
    point("size 10 min 20 max 5", 20.3f, 20.3f, 10, 20, 5, 1, 1);
    point("size 30 min 20 max 5", 60.3f, 20.3f, 30, 20, 5, 1, 1);
    point("size 3 min 20 max 5", 100.3f, 20.3f, 3, 20, 5, 1, 1);
    point("size 10 min 0 max 0", 140.3f, 20.3f, 10, 0, 0, 1, 1);
    point("size 1e30", 128.3f, 128.3f, 1e30f, 0, 255, 1, 1);
    point("size inf", 128.3f, 128.3f, INFINITY, 0, 255, 1, 1);
    point("size 10 min 300 max 400", 128.3f, 128.3f, 10, 300, 400, 1, 0);
    point("size 1e30 max FLT_MAX", 128.3f, 128.3f, 1e30f, 0, FLT_MAX, 1, 0);
    /* Attenuation (the eye distance is 0 here, so the factor is 1 / sqrt(|a|)). */
    point("atten a 4", 180.3f, 20.3f, 10, 0, 255, 4, 1);
    point("atten a -4", 220.3f, 20.3f, 10, 0, 255, -4, 1);
    point("atten a 0", 128.3f, 128.3f, 10, 0, 255, 0, 1);
    point("atten a inf", 20.3f, 60.3f, 10, 0, 255, INFINITY, 1);
    point("atten a inf min 5", 60.3f, 60.3f, 10, 5, 255, INFINITY, 1);
    point("atten a 1 min 20 max 5", 100.3f, 60.3f, 10, 20, 5, 1, 1);
    {
        GLfloat one[3] = {1, 0, 0};
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, one);
        glPointParameterf(GL_POINT_SIZE_MIN, 0);
        glPointParameterf(GL_POINT_SIZE_MAX, 255);
    }

    /* Garbage vertices: clip coordinates straight from the pool (identity matrices). */
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < NV; i++) {
        for (k = 0; k < 4; k++) {
            unsigned u = rnd() % 10, bits;
            float x;
            switch (u) {
            case 0: x = 0; break;
            case 1: x = -1; break;
            case 2: x = 2147483647.0f; break;
            case 3: x = NAN; break;
            case 4: x = INFINITY; break;
            case 5: x = -INFINITY; break;
            case 6: x = 1e30f; break;
            case 7:
                bits = rnd() ^ (rnd() << 16);
                memcpy(&x, &bits, 4);
                break;
            default: x = frand(-1, 1);
            }
            v[4 * i + k] = x;
        }
        col[3 * i + 0] = (float)(i % 7) / 6.0f;
        col[3 * i + 1] = (float)(i % 11) / 10.0f;
        col[3 * i + 2] = (float)(i % 5) / 4.0f;
    }
    for (i = 0; i < NI; i++)
        idx[i] = rnd() % NV;
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, col);
    glPointSize(1e30f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    draw_counted("polygon mode point, garbage vertices", GL_TRIANGLES, NI, idx);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineWidth(1e30f);
    draw_counted("polygon mode line width 1e30, garbage vertices", GL_TRIANGLES, 600, idx);
    glLineWidth(1);
    /* The same vertices as points, with the colour buffer kept from the triangles' points. */
    draw_counted("points, garbage vertices", GL_POINTS, NI, idx);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    return tc_end();
}
