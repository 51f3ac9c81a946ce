/* glx_check: GLX behaviour a program sees, printed one fact a line so that luz's output can be
 * compared with Mesa's (`glx_check`), plus the error cases of GLX 1.4 (`glx_check --errors`,
 * luz only: Mesa crashes on a bogus GLXContext).
 * Checks: version and strings; the first config of a waffle-style request; rendering into an
 * unmapped window, a mapped double-buffered window (shown at glXSwapBuffers), a single-buffered
 * window (shown at glFlush), a resized window, the swap of a window the context is not bound to,
 * front-buffer drawing in a double-buffered window, a separate read drawable, a GLX pixmap and a
 * pbuffer; errors through the X
 * error handler: BadMatch (other visual), GLXBadDrawable (destroyed window), GLXBadContext. */
#include <GL/gl.h>
#include <GL/glx.h>
/* GLX error numbers (GL/glxproto.h needs the X server headers). */
#define GLXBadContext 0
#define GLXBadDrawable 2
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int last_error, error_count;
static int handler(Display *d, XErrorEvent *e)
{
    (void)d;
    last_error = e->error_code;
    error_count++;
    return 0;
}

static GLXFBConfig choose(Display *dpy, int double_buffered)
{
    int attrs[] = {GLX_BUFFER_SIZE, 24, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_ALPHA_SIZE, 8,
                   GLX_DEPTH_SIZE, 24, GLX_STENCIL_SIZE, 1, GLX_SAMPLE_BUFFERS, 0, GLX_SAMPLES, 0,
                   GLX_DOUBLEBUFFER, double_buffered, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, None};
    int n = 0;
    GLXFBConfig *list = glXChooseFBConfig(dpy, DefaultScreen(dpy), attrs, &n);
    if (!list || n < 1)
        return NULL;
    GLXFBConfig c = list[0];
    XFree(list);
    return c;
}

static Window make_window(Display *dpy, XVisualInfo *vi, int w, int h)
{
    XSetWindowAttributes a;
    a.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    a.border_pixel = 0;
    a.background_pixmap = None;
    return XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, w, h, 0, vi->depth, InputOutput, vi->visual,
                         CWColormap | CWBorderPixel | CWBackPixmap, &a);
}

/* The colour at (x, y) of an X drawable, as 0xRRGGBB. */
static unsigned long pixel_at(Display *dpy, Drawable d, int x, int y)
{
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, d, x, y, 1, 1, AllPlanes, ZPixmap);
    if (!img)
        return 0xdeadbeef;
    unsigned long p = XGetPixel(img, 0, 0) & 0xffffff;
    XDestroyImage(img);
    return p;
}

static void map_and_wait(Display *dpy, Window w)
{
    XSelectInput(dpy, w, StructureNotifyMask);
    XMapWindow(dpy, w);
    XEvent ev;
    do
        XNextEvent(dpy, &ev);
    while (ev.type != MapNotify);
}

typedef void (*readpixels_fn)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *);

static void report_read(const char *what, int x, int y)
{
    readpixels_fn rp = (readpixels_fn)glXGetProcAddressARB((const GLubyte *)"glReadPixels");
    if (!rp) {
        printf("%s readpixels: (absent)\n", what);
        return;
    }
    unsigned char px[4] = {0};
    rp(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%s readpixels: %d %d %d %d\n", what, px[0], px[1], px[2], px[3]);
}

int main(int argc, char **argv)
{
    int errors = argc > 1 && !strcmp(argv[1], "--errors");
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "glx_check: no display\n");
        return 1;
    }
    XSetErrorHandler(handler);
    int eb = 0, evb = 0, major = 0, minor = 0;
    printf("query extension: %d\n", glXQueryExtension(dpy, &eb, &evb));
    int qv = glXQueryVersion(dpy, &major, &minor);
    printf("query version: %d\n", qv);
    printf("extensions string not null: %d\n", glXQueryExtensionsString(dpy, DefaultScreen(dpy)) != NULL);

    GLXFBConfig dbl = choose(dpy, True), sgl = choose(dpy, False);
    printf("configs found: %d %d\n", dbl != NULL, sgl != NULL);
    if (!dbl || !sgl)
        return 1;
    int v, id;
    const int names[] = {GLX_DOUBLEBUFFER, GLX_RED_SIZE, GLX_ALPHA_SIZE, GLX_DEPTH_SIZE, GLX_STENCIL_SIZE,
                         GLX_RENDER_TYPE};
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++) {
        glXGetFBConfigAttrib(dpy, dbl, names[i], &v);
        printf("first double config attrib 0x%x: %d\n", names[i], v);
    }
    printf("fbconfig id query: %d\n", glXGetFBConfigAttrib(dpy, dbl, GLX_FBCONFIG_ID, &id));
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, dbl);
    XVisualInfo *vs = glXGetVisualFromFBConfig(dpy, sgl);
    printf("visuals: %d %d depth %d\n", vi != NULL, vs != NULL, vi ? vi->depth : 0);

    /* An unmapped double-buffered window: rendering and readback work before mapping. */
    GLXContext ctx = glXCreateNewContext(dpy, dbl, GLX_RGBA_TYPE, NULL, True);
    Window win = make_window(dpy, vi, 64, 48);
    printf("make current unmapped: %d\n", glXMakeCurrent(dpy, win, ctx));
    printf("current: %d %d %d\n", glXGetCurrentContext() == ctx, glXGetCurrentDrawable() == win,
           glXGetCurrentDisplay() == dpy);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    report_read("unmapped", 10, 10);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("viewport: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);

    /* Mapped: glXSwapBuffers shows the back buffer. A triangle in the lower half checks the
     * orientation (GL's row 0 is the bottom of the window). */
    map_and_wait(dpy, win);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 0);
    glVertex2f(-1, 0);
    glEnd();
    glXSwapBuffers(dpy, win);
    printf("swap: top %06lx bottom %06lx\n", pixel_at(dpy, win, 5, 5), pixel_at(dpy, win, 5, 42));

    /* Resized: the next frame is drawn at the new size. */
    XResizeWindow(dpy, win, 80, 60);
    XSync(dpy, False);
    glXSwapBuffers(dpy, win);
    glViewport(0, 0, 80, 60);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    unsigned w = 0, h = 0;
    glXQueryDrawable(dpy, win, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, win, GLX_HEIGHT, &h);
    printf("resized: %ux%u corner %06lx\n", w, h, pixel_at(dpy, win, 79, 59));

    /* glXSwapBuffers of a window the current context is not bound to shows that window's back
     * buffer (GLX 1.4 section 3.3.10). luz only (--errors): Mesa's direct context sends that
     * swap to the X server, whose GLX does not know the window (BadMatch under Xvfb). */
    if (errors) {
        Window win2 = make_window(dpy, vi, 24, 24);
        XMoveWindow(dpy, win2, 300, 300); /* clear of the first window, which XGetImage must see */
        map_and_wait(dpy, win2);
        glXMakeCurrent(dpy, win2, ctx);
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        glXMakeCurrent(dpy, win, ctx);
        glXSwapBuffers(dpy, win2);
        XSync(dpy, False);
        printf("swap of another window: %06lx\n", pixel_at(dpy, win2, 12, 12));
        XUnmapWindow(dpy, win2);
    }

    /* Drawing into the front buffer of a double-buffered window shows at glFlush. */
    glDrawBuffer(GL_FRONT);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    XSync(dpy, False);
    printf("front buffer flush: %06lx\n", pixel_at(dpy, win, 5, 5));
    glDrawBuffer(GL_BACK);

    /* glXMakeContextCurrent with a read drawable of its own: glReadPixels reads its buffers. */
    Window win3 = make_window(dpy, vi, 16, 16);
    XMoveWindow(dpy, win3, 400, 100);
    map_and_wait(dpy, win3);
    glXMakeCurrent(dpy, win3, ctx);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("make context current draw+read: %d\n", glXMakeContextCurrent(dpy, win, win3, ctx));
    printf("current read drawable: %d\n", glXGetCurrentReadDrawable() == win3);
    report_read("read drawable", 8, 8);
    glXMakeCurrent(dpy, win, ctx);
    XUnmapWindow(dpy, win3);

    /* Single-buffered: glFlush shows the front buffer. */
    GLXContext sctx = glXCreateNewContext(dpy, sgl, GLX_RGBA_TYPE, NULL, True);
    Window swin = make_window(dpy, vs, 32, 32);
    map_and_wait(dpy, swin);
    printf("make current single: %d\n", glXMakeCurrent(dpy, swin, sctx));
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    printf("single flush: %06lx\n", pixel_at(dpy, swin, 16, 16));
    GLint db = -1;
    glGetIntegerv(GL_DRAW_BUFFER, &db);
    printf("single draw buffer: 0x%x\n", db);

    /* A GLX pixmap (single-buffered config). */
    Pixmap pm = XCreatePixmap(dpy, RootWindow(dpy, vs->screen), 16, 16, vs->depth);
    GLXPixmap gpm = glXCreatePixmap(dpy, sgl, pm, NULL);
    printf("make current pixmap: %d\n", glXMakeCurrent(dpy, gpm, sctx));
    glClearColor(0, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("pixmap: %06lx\n", pixel_at(dpy, pm, 8, 8));

    /* A pbuffer. */
    int pattrs[] = {GLX_PBUFFER_WIDTH, 20, GLX_PBUFFER_HEIGHT, 10, None};
    GLXPbuffer pb = glXCreatePbuffer(dpy, sgl, pattrs);
    glXQueryDrawable(dpy, pb, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, pb, GLX_HEIGHT, &h);
    printf("pbuffer: %d %ux%u\n", pb != 0, w, h);
    printf("make current pbuffer: %d\n", glXMakeContextCurrent(dpy, pb, pb, sctx));
    glClearColor(0.5, 0.5, 0.5, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    report_read("pbuffer", 19, 9);
    glGetIntegerv(GL_VIEWPORT, vp);
    printf("pbuffer viewport: %d %d %d %d\n", vp[0], vp[1], vp[2], vp[3]);
    /* Events (GLX 1.4 section 3.3.9): the mask glXSelectEvent stores, per drawable. */
    unsigned long selected = 99;
    unsigned int event_mask = 99;
    glXGetSelectedEvent(dpy, pb, &selected);
    printf("pbuffer events before: 0x%lx\n", selected);
    glXSelectEvent(dpy, pb, GLX_PBUFFER_CLOBBER_MASK);
    glXGetSelectedEvent(dpy, pb, &selected);
    glXQueryDrawable(dpy, pb, GLX_EVENT_MASK, &event_mask);
    printf("pbuffer events selected: 0x%lx query 0x%x\n", selected, event_mask);
    glXSelectEvent(dpy, pb, 0);
    glXGetSelectedEvent(dpy, pb, &selected);
    printf("pbuffer events cleared: 0x%lx\n", selected);
    printf("gl errors: 0x%x\n", glGetError());
    printf("x errors so far: %d\n", error_count);

    glXMakeCurrent(dpy, None, NULL);
    printf("released: %d\n", glXGetCurrentContext() == NULL);
    glXDestroyPbuffer(dpy, pb);
    glXDestroyPixmap(dpy, gpm);
    XFreePixmap(dpy, pm);

    if (errors) {
        XSync(dpy, False);
        /* A window of another visual (DirectColor, or another depth). */
        XVisualInfo t;
        int n = 0;
        t.screen = DefaultScreen(dpy);
        t.class = DirectColor;
        t.depth = vi->depth;
        XVisualInfo *other = XGetVisualInfo(dpy, VisualScreenMask | VisualClassMask | VisualDepthMask, &t, &n);
        if (other) {
            Window ow = make_window(dpy, other, 16, 16);
            XSync(dpy, False);
            error_count = 0;
            int r = glXMakeCurrent(dpy, ow, ctx);
            XSync(dpy, False);
            printf("other visual: returned %d, errors %d, code %d (BadMatch %d)\n", r, error_count, last_error, BadMatch);
            XDestroyWindow(dpy, ow);
        } else {
            printf("other visual: none on this server\n");
        }
        /* A destroyed window. */
        Window dead = make_window(dpy, vi, 16, 16);
        XDestroyWindow(dpy, dead);
        XSync(dpy, False);
        error_count = 0;
        int r = glXMakeCurrent(dpy, dead, ctx);
        printf("destroyed window: returned %d, errors %d, glx code %d (GLXBadDrawable %d)\n", r, error_count,
               last_error - eb, GLXBadDrawable);
        /* glXSelectEvent / glXGetSelectedEvent of a drawable that does not exist. */
        unsigned long ev = 99;
        error_count = 0;
        glXSelectEvent(dpy, 0x7fffff0, GLX_PBUFFER_CLOBBER_MASK);
        glXGetSelectedEvent(dpy, 0x7fffff0, &ev);
        XSync(dpy, False);
        printf("events of a bad drawable: errors %d, glx code %d (GLXBadDrawable %d), mask 0x%lx\n", error_count,
               last_error - eb, GLXBadDrawable, ev);
        /* A bad context. */
        error_count = 0;
        r = glXMakeCurrent(dpy, win, (GLXContext)(void *)&t);
        printf("bad context: returned %d, errors %d, glx code %d (GLXBadContext %d)\n", r, error_count,
               last_error - eb, GLXBadContext);
        error_count = 0;
        glXDestroyContext(dpy, (GLXContext)(void *)&t);
        printf("destroy bad context: errors %d, glx code %d\n", error_count, last_error - eb);
        /* A missing display. */
        printf("null display: version %d, visual %p, make current %d\n", glXQueryVersion(NULL, &major, &minor),
               (void *)glXChooseVisual(NULL, 0, (int[]){GLX_RGBA, None}), glXMakeCurrent(NULL, win, ctx));
        /* Destroying the current context frees it at release. */
        GLXContext c2 = glXCreateNewContext(dpy, dbl, GLX_RGBA_TYPE, NULL, True);
        glXMakeCurrent(dpy, win, c2);
        glXDestroyContext(dpy, c2);
        printf("destroyed while current still current: %d\n", glXGetCurrentContext() == c2);
        glXMakeCurrent(dpy, None, NULL);
        error_count = 0;
        r = glXMakeCurrent(dpy, win, c2);
        printf("destroyed context after release: returned %d, glx code %d\n", r, last_error - eb);
    }
    glXDestroyContext(dpy, ctx);
    glXDestroyContext(dpy, sctx);
    XFree(vi);
    XFree(vs);
    XDestroyWindow(dpy, win);
    XDestroyWindow(dpy, swin);
    XCloseDisplay(dpy);
    printf("done\n");
    return 0;
}
