/* select_feedback: selection and feedback (OpenGL 1.5 sections 5.2, 5.3). Hit records of
 * triangles, lines and points under changing names (z range as unsigned 2^32-1 scaled values),
 * culling, clipping and the scissor test in selection, buffer overflow (-1), the name stack
 * errors, compiled name commands, feedback of points, lines, coloured and textured triangles in
 * every feedback type, polygon mode POINT, glPassThrough, and the queries of table 6.31. The
 * buffers are printed value by value; the image is the cleared buffer. No lighting: softpipe's
 * draw module crashes compiling a lit vertex stage in FEEDBACK mode (luz's unit tests have the
 * lit triangle).
 *
 * Left out where luz follows the spec and llvmpipe does not (see crates/luz/src/select.rs):
 * llvmpipe enters SELECT mode after the INVALID_OPERATION of a missing buffer, splits polygons
 * into triangles, gives no tokens for polygons in LINE mode, ignores flat shading, and writes
 * LINE_TOKEN where the stipple counter was reset; LINE_RESET_TOKEN is printed as LINE_TOKEN.
 */
#include "common.h"

static void dump_select(const char *label, const GLuint *b, int n)
{
    int i;
    fprintf(tc_q, "%s:", label);
    for (i = 0; i < n; i++)
        fprintf(tc_q, " %u", b[i]);
    fputc('\n', tc_q);
}

static void dump_feedback(const char *label, GLfloat *b, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (b[i] == GL_LINE_RESET_TOKEN)
            b[i] = GL_LINE_TOKEN;
    q_floats(label, b, n);
}

static void tri(float z0, float z1, float z2)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, z0);
    glVertex3f(0.5f, -0.5f, z1);
    glVertex3f(0.0f, 0.5f, z2);
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint sel[64];
    GLfloat fb[512];
    GLint n, v;
    void *p;
    tc_begin(argc, argv);

    /* errors before any buffer */
    glRenderMode(GL_SELECT);
    q_err("select without buffer");
    glRenderMode(GL_RENDER);
    glRenderMode(GL_FEEDBACK);
    q_err("feedback without buffer");
    glRenderMode(GL_RENDER);
    glSelectBuffer(-1, sel);
    q_err("select buffer -1");
    glFeedbackBuffer(-1, GL_2D, fb);
    q_err("feedback buffer -1");
    glFeedbackBuffer(4, GL_RGBA, fb);
    q_err("feedback buffer bad type");
    glLoadName(3);
    q_err("load name in render");
    glPopName();
    q_err("pop name in render");
    glPushName(1);
    q_int("name stack depth in render", GL_NAME_STACK_DEPTH, 1);
    q_int("max name stack depth", GL_MAX_NAME_STACK_DEPTH, 1);

    /* selection: one triangle at three depths, names changing */
    memset(sel, 0xee, sizeof sel);
    glSelectBuffer(64, sel);
    q_int("selection buffer size", GL_SELECTION_BUFFER_SIZE, 1);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    q_printf("selection pointer ok %d", p == (void *)sel);
    n = glRenderMode(GL_SELECT);
    q_printf("enter select %d", n);
    glGetIntegerv(GL_RENDER_MODE, &v);
    q_printf("render mode %x", v);
    glSelectBuffer(64, sel);
    q_err("select buffer in select");
    glLoadName(3);
    q_err("load name on empty stack");
    glPopName();
    q_err("pop name empty");
    glInitNames();
    glPushName(7);
    tri(0.0f, 0.5f, -0.5f);
    glLoadName(8);
    q_int("name stack depth", GL_NAME_STACK_DEPTH, 1);
    glPushName(9);
    glBegin(GL_LINES);
    glVertex3f(-2, 0, 0.25f);
    glVertex3f(2, 0, 0.75f);
    glEnd();
    glPopName();
    glLoadName(10);
    /* outside the view volume: no hit */
    glBegin(GL_POINTS);
    glVertex3f(3, 0, 0);
    glEnd();
    glLoadName(11);
    glBegin(GL_POINTS);
    glVertex3f(0.25f, 0.25f, 1.0f);
    glVertex3f(0.25f, 0.25f, -1.0f);
    glEnd();
    glLoadName(12);
    /* back-facing, culled */
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0);
    glVertex3f(0.0f, 0.5f, 0);
    glVertex3f(0.5f, -0.5f, 0);
    glEnd();
    glDisable(GL_CULL_FACE);
    glLoadName(13);
    glRectf(-0.25f, -0.25f, 0.25f, 0.25f);
    glLoadName(14);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadName(15);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1, 1);
    tri(0.2f, 0.2f, 0.2f);
    glDisable(GL_SCISSOR_TEST);
    for (v = 0; v < 70; v++)
        glPushName(v);
    q_err("push name overflow");
    q_int("name stack depth full", GL_NAME_STACK_DEPTH, 1);
    glInitNames();
    q_int("name stack depth after init", GL_NAME_STACK_DEPTH, 1);
    glPushName(99);
    glPopName();
    glPopName();
    q_err("pop name underflow");
    n = glRenderMode(GL_RENDER);
    q_printf("hits %d", n);
    dump_select("select buffer", sel, 64);
    q_int("name stack depth after", GL_NAME_STACK_DEPTH, 1);

    /* overflow */
    memset(sel, 0xee, sizeof sel);
    glSelectBuffer(5, sel);
    glRenderMode(GL_SELECT);
    glPushName(1);
    glPushName(2);
    tri(0, 0, 0);
    glLoadName(3);
    tri(0.5f, 0.5f, 0.5f);
    n = glRenderMode(GL_RENDER);
    q_printf("overflow hits %d", n);
    dump_select("overflow buffer", sel, 8);

    /* exact fit */
    memset(sel, 0xee, sizeof sel);
    glSelectBuffer(4, sel);
    glRenderMode(GL_SELECT);
    glPushName(5);
    tri(1, 1, 1);
    n = glRenderMode(GL_SELECT);
    q_printf("fit hits %d", n);
    tri(0, 0, 0);
    n = glRenderMode(GL_RENDER);
    q_printf("fit hits 2 %d", n);
    dump_select("fit buffer", sel, 8);

    /* compiled name commands */
    glNewList(1, GL_COMPILE);
    glInitNames();
    glPushName(21);
    glPassThrough(5);
    glLoadName(22);
    glEndList();
    memset(sel, 0xee, sizeof sel);
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    glPushName(20);
    tri(0, 0, 0);
    glCallList(1);
    tri(0.5f, 0.5f, 0.5f);
    n = glRenderMode(GL_RENDER);
    q_printf("list hits %d", n);
    dump_select("list buffer", sel, 16);

    /* feedback */
    glFeedbackBuffer(512, GL_3D_COLOR, fb);
    q_int("feedback buffer size", GL_FEEDBACK_BUFFER_SIZE, 1);
    q_int("feedback buffer type", GL_FEEDBACK_BUFFER_TYPE, 1);
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
    q_printf("feedback pointer ok %d", p == (void *)fb);
    memset(fb, 0, sizeof fb);
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(512, GL_3D_COLOR, fb);
    q_err("feedback buffer in feedback");
    glPassThrough(42.5f);
    glColor4f(1, 0.5f, 0.25f, 1);
    glBegin(GL_POINTS);
    glVertex3f(0, 0, 0);
    glVertex3f(3, 0, 0);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.5f, 0);
    glColor3f(0, 1, 0);
    glVertex3f(0.5f, -0.5f, 0.5f);
    glColor3f(0, 0, 1);
    glVertex3f(0.5f, 0.5f, -0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(-0.5f, 0, 0);
    glVertex3f(0.5f, 0, 0);
    glVertex3f(-0.5f, 0.25f, 0);
    glVertex3f(0.5f, 0.25f, 0);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex3f(-0.5f, 0, 0);
    glVertex3f(0.5f, 0, 0);
    glVertex3f(0, 0.5f, 0);
    glEnd();
    n = glRenderMode(GL_RENDER);
    q_printf("feedback count %d", n);
    dump_feedback("feedback points lines", fb, n);

    /* every type, a textured triangle under a perspective */
    {
        static const GLenum types[5] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                        GL_4D_COLOR_TEXTURE};
        int t;
        glMatrixMode(GL_PROJECTION);
        glFrustum(-1, 1, -1, 1, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        for (t = 0; t < 5; t++) {
            char label[64];
            memset(fb, 0, sizeof fb);
            glFeedbackBuffer(512, types[t], fb);
            glRenderMode(GL_FEEDBACK);
            glBegin(GL_TRIANGLES);
            glColor3f(1, 0, 0);
            glTexCoord4f(0, 0.5f, 0.25f, 1);
            glVertex3f(-1, -1, -2);
            glColor3f(0, 1, 0);
            glTexCoord2f(1, 0);
            glVertex3f(1, -1, -4);
            glColor3f(0, 0, 1);
            glTexCoord2f(0.5f, 1);
            glVertex3f(0, 1, -3);
            glEnd();
            n = glRenderMode(GL_RENDER);
            snprintf(label, sizeof label, "type %d count %d", t, n);
            dump_feedback(label, fb, n);
        }
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
    }

    /* polygon mode POINT, a culled triangle */
    glFeedbackBuffer(512, GL_2D, fb);
    memset(fb, 0, sizeof fb);
    glRenderMode(GL_FEEDBACK);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glVertex2f(0.5f, -0.5f);
    glEnd();
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(-0.5f, 0.5f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    n = glRenderMode(GL_RENDER);
    q_printf("polygon count %d", n);
    dump_feedback("polygons", fb, n);

    /* overflow */
    glFeedbackBuffer(5, GL_3D, fb);
    memset(fb, 0, sizeof fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glVertex2f(0.5f, 0);
    glEnd();
    n = glRenderMode(GL_RENDER);
    q_printf("feedback overflow %d", n);
    dump_feedback("feedback overflow buffer", fb, 8);
    q_int("render mode end", GL_RENDER_MODE, 1);
    return tc_end();
}
