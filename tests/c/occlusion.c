/* occlusion: SAMPLES_PASSED occlusion queries (OpenGL 1.5 section 4.1.6A, 6.1.12,
 * GL_ARB_occlusion_query). Counts of quads hidden by depth, cut by the scissor box, failing the
 * stencil and alpha tests, with colour writes off; points, lines, a triangle, glBitmap,
 * glDrawPixels and glCopyPixels; glClear counting nothing; queries compiled into a display list;
 * the query state (QUERY_COUNTER_BITS, CURRENT_QUERY, IsQuery, RESULT_AVAILABLE) and the errors
 * of section 4.1.6A as Mesa reports them. */
#include "common.h"

static GLuint result(GLuint id)
{
    GLuint v = 12345;
    glGetQueryObjectuiv(id, GL_QUERY_RESULT, &v);
    return v;
}

static void q_result(const char *label, GLuint id)
{
    GLint avail = -1, iv = -1;
    GLuint uv = result(id);
    glGetQueryObjectiv(id, GL_QUERY_RESULT_AVAILABLE, &avail);
    glGetQueryObjectiv(id, GL_QUERY_RESULT, &iv);
    q_printf("%s: %u (iv %d) available %d", label, uv, iv, avail);
    q_err(label);
}

static void q_current(const char *label)
{
    GLint v = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    q_printf("%s: current query %d", label, v);
}

static void rect(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* The samples of `draw` run inside a query on `id`. */
#define COUNT(label, id, draw)                                                                     \
    do {                                                                                           \
        glBeginQuery(GL_SAMPLES_PASSED, id);                                                       \
        draw;                                                                                      \
        glEndQuery(GL_SAMPLES_PASSED);                                                             \
        q_result(label, id);                                                                       \
    } while (0)

int main(int argc, char **argv)
{
    GLuint ids[3] = {0, 0, 0}, big = 1000;
    GLint v = -1;
    GLubyte bits[8] = {0xff, 0x81, 0x81, 0x99, 0x99, 0x81, 0x81, 0xff};
    GLubyte pixels[8 * 8 * 4];
    const char *ext;
    int i;

    tc_begin(argc, argv);
    tc_ortho_pixels();
    ext = (const char *)glGetString(GL_EXTENSIONS);
    q_printf("extension advertised: %d", ext && strstr(ext, "GL_ARB_occlusion_query ") != NULL);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    q_printf("counter bits: %d", v);
    q_current("initial");
    q_err("initial");

    /* errors before any query */
    glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v);
    q_err("GetQueryiv bad target");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    q_err("GetQueryiv bad pname");
    glGenQueries(-1, ids);
    q_err("GenQueries negative");
    glDeleteQueries(-1, ids);
    q_err("DeleteQueries negative");
    glGenQueries(3, ids);
    q_printf("names: %u %u %u", ids[0], ids[1], ids[2]);
    q_printf("IsQuery of a generated name: %d", (int)glIsQuery(ids[0]));
    q_printf("IsQuery of 0: %d", (int)glIsQuery(0));
    glGetQueryObjectiv(ids[0], GL_QUERY_RESULT, &v);
    q_err("GetQueryObject of a name never begun");
    glGetQueryObjectiv(0, GL_QUERY_RESULT, &v);
    q_err("GetQueryObject of 0");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    q_err("BeginQuery 0");
    glBeginQuery(GL_TEXTURE_2D, ids[0]);
    q_err("BeginQuery bad target");
    glEndQuery(GL_SAMPLES_PASSED);
    q_err("EndQuery without a query");
    glEndQuery(GL_TEXTURE_2D);
    q_err("EndQuery bad target");

    /* an active query */
    glColor3f(1, 0, 0);
    glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
    q_err("BeginQuery");
    q_current("active");
    q_printf("IsQuery active: %d", (int)glIsQuery(ids[0]));
    glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
    q_err("BeginQuery while active");
    glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
    q_err("BeginQuery of the active query");
    glGetQueryObjectuiv(ids[0], GL_QUERY_RESULT, (GLuint *)&v);
    q_err("GetQueryObject of the active query");
    glGetQueryObjectuiv(ids[0], GL_QUERY_RESULT_AVAILABLE, (GLuint *)&v);
    q_err("GetQueryObject available of the active query");
    rect(10, 10, 20, 20, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    q_err("EndQuery");
    q_current("ended");
    q_result("10x10 quad", ids[0]);
    glGetQueryObjectiv(ids[0], GL_CURRENT_QUERY, &v);
    q_err("GetQueryObject bad pname");
    glGetQueryObjectiv(ids[2], GL_CURRENT_QUERY, &v);
    q_err("GetQueryObject bad pname and never begun");

    /* draws accumulate; a new BeginQuery starts from 0 */
    glColor3f(0, 1, 0);
    COUNT("two quads", ids[0], (rect(30, 10, 40, 20, 0), rect(30, 30, 35, 40, 0)));
    COUNT("nothing drawn", ids[0], (void)0);
    COUNT("glClear", ids[0], glClear(GL_COLOR_BUFFER_BIT));

    /* depth: the left half of the area is nearer already (window z 0.25) */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0, 0, 1);
    rect(50, 10, 55, 20, 0.5f);
    glColor3f(1, 1, 0);
    COUNT("half hidden by depth", ids[1], rect(50, 10, 60, 20, 0));
    COUNT("all hidden by depth", ids[1], rect(50, 10, 60, 20, 0));
    glDepthFunc(GL_LEQUAL);
    COUNT("LEQUAL again", ids[1], rect(50, 10, 60, 20, 0));
    glDepthMask(GL_FALSE);
    COUNT("depth mask off", ids[1], rect(50, 10, 60, 20, -0.5f));
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    COUNT("depth test disabled", ids[1], rect(50, 10, 60, 20, 0));

    /* stencil, alpha, scissor, colour mask */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, ~0u);
    COUNT("stencil never", ids[1], rect(70, 10, 80, 20, 0));
    glStencilFunc(GL_ALWAYS, 1, ~0u);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0, 1, 1);
    COUNT("stencil always, writing 1", ids[1], rect(70, 10, 75, 20, 0));
    glStencilFunc(GL_EQUAL, 1, ~0u);
    glColor3f(1, 0, 1);
    COUNT("stencil equal 1", ids[1], rect(70, 10, 80, 20, 0));
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1, 1, 1, 0.25f);
    COUNT("alpha test fails", ids[1], rect(90, 10, 100, 20, 0));
    glColor4f(1, 1, 1, 0.75f);
    COUNT("alpha test passes", ids[1], rect(90, 10, 100, 20, 0));
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(105, 12, 5, 4);
    COUNT("scissor 5x4", ids[1], rect(100, 10, 120, 20, 0));
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    COUNT("colour mask off", ids[1], rect(120, 10, 130, 20, 0));
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDrawBuffer(GL_NONE);
    COUNT("draw buffer NONE", ids[1], rect(120, 10, 130, 20, 0));
    glDrawBuffer(GL_FRONT_AND_BACK);
    COUNT("draw buffer FRONT_AND_BACK", ids[1], rect(120, 30, 130, 40, 0));
    glDrawBuffer(GL_FRONT);
    COUNT("partly outside the window", ids[1], rect(250, 10, 266, 20, 0));

    /* other primitives */
    glColor3f(1, 0.5f, 0);
    glPointSize(3);
    COUNT("3-pixel points", ids[2], (glBegin(GL_POINTS), glVertex2f(10.5f, 50.5f), glVertex2f(20.5f, 50.5f), glEnd()));
    glPointSize(1);
    COUNT("line", ids[2], (glBegin(GL_LINES), glVertex2f(30, 50.5f), glVertex2f(70, 50.5f), glEnd()));
    COUNT("line strip", ids[2], (glBegin(GL_LINE_STRIP), glVertex2f(80, 45), glVertex2f(100, 60), glVertex2f(120, 47), glEnd()));
    COUNT("triangle", ids[2], (glBegin(GL_TRIANGLES), glVertex2f(130.25f, 45.25f), glVertex2f(170.25f, 52.25f), glVertex2f(141.25f, 77.25f), glEnd()));
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    COUNT("outlined quad", ids[2], rect(180.5f, 45.5f, 200.5f, 60.5f, 0));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* pixel rectangles */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(10, 80);
    COUNT("glBitmap", ids[2], glBitmap(8, 8, 0, 0, 0, 0, bits));
    for (i = 0; i < 8 * 8 * 4; i++)
        pixels[i] = (GLubyte)(i * 7);
    glRasterPos2i(30, 80);
    COUNT("glDrawPixels 8x8", ids[2], glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    glPixelZoom(2, 3);
    glRasterPos2i(50, 80);
    COUNT("glDrawPixels zoomed 2x3", ids[2], glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    glPixelZoom(1, 1);
    glRasterPos2i(80, 80);
    COUNT("glCopyPixels 10x10", ids[2], glCopyPixels(10, 10, 10, 10, GL_COLOR));
    /* the right half of the rectangle's place is nearer already (window z 0.25) */
    glEnable(GL_DEPTH_TEST);
    rect(104, 80, 108, 88, 0.5f);
    glRasterPos3f(100, 80, 0);
    COUNT("glDrawPixels half behind depth", ids[2], glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, pixels));
    glRasterPos3f(110, 80, 0);
    COUNT("glBitmap with depth test", ids[2], glBitmap(8, 8, 0, 0, 0, 0, bits));
    glDisable(GL_DEPTH_TEST);

    /* a name never generated becomes a query at BeginQuery */
    COUNT("unused name", big, rect(140, 10, 144, 14, 0));
    q_printf("IsQuery unused name after use: %d", (int)glIsQuery(big));

    /* compiled into a display list */
    glNewList(5, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, ids[2]);
    rect(150, 10, 156, 16, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    q_err("list compiled");
    q_current("after compiling");
    glCallList(5);
    q_result("display list", ids[2]);

    /* deleting the active query ends it */
    glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
    rect(160, 10, 170, 20, 0);
    glDeleteQueries(1, &ids[1]);
    q_err("DeleteQueries active");
    q_current("after deleting the active query");
    q_printf("IsQuery deleted: %d", (int)glIsQuery(ids[1]));
    glEndQuery(GL_SAMPLES_PASSED);
    q_err("EndQuery after deleting");
    glGetQueryObjectuiv(ids[1], GL_QUERY_RESULT, (GLuint *)&v);
    q_err("GetQueryObject deleted");
    glBeginQuery(GL_SAMPLES_PASSED, ids[1]);
    glEndQuery(GL_SAMPLES_PASSED);
    q_result("deleted name begun again", ids[1]);

    /* the ARB names */
    glBeginQueryARB(GL_SAMPLES_PASSED_ARB, ids[0]);
    rect(180, 10, 183, 13, 0);
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);
    v = -1;
    glGetQueryObjectivARB(ids[0], GL_QUERY_RESULT_ARB, &v);
    q_printf("ARB names: %d IsQueryARB %d", v, (int)glIsQueryARB(ids[0]));
    glDeleteQueriesARB(3, ids);
    q_printf("deleted all: %d %d %d", (int)glIsQuery(ids[0]), (int)glIsQuery(ids[1]), (int)glIsQuery(ids[2]));

    /* inside glBegin/glEnd */
    glBegin(GL_POINTS);
    glBeginQuery(GL_SAMPLES_PASSED, ids[0]);
    glEnd();
    q_err("BeginQuery inside glBegin");
    q_current("after BeginQuery inside glBegin");
    return tc_end();
}
