/* rt_glx.h: the GLX half of the fuzzer's run time (with -DRT_GLX; --emit-c embeds it after rt.h).
 *
 * In: $DISPLAY (an Xvfb the runner starts). Out: rt_setup makes two windows (one from
 * glXChooseVisual, one from a GLXFBConfig, also wrapped by glXCreateWindow), two GLX pixmaps (the
 * GLX 1.2 and 1.3 calls), a pbuffer and three contexts sharing lists and textures with the first,
 * and makes the first window current. rt_glx(op, key) makes one random GLX call over them:
 * glXMakeCurrent / glXMakeContextCurrent with any drawable (None and a destroyed one included) and
 * any context (NULL included), glXSwapBuffers, glXWaitGL/X, glXQuery*, glXGet*, glXCopyContext,
 * window resizes, pixmap and pbuffer re-creation, glXUseXFont.
 * Invariant: X errors (BadMatch from a drawable of another config, GLXBadDrawable) go to a handler
 * that counts them; they never end the process.
 */
#ifndef LUZ_FUZZ_RT_GLX_H
#define LUZ_FUZZ_RT_GLX_H

#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

static Display *rt_dpy;
static XVisualInfo *rt_vi;
static GLXFBConfig rt_cfg;
static Window rt_win[2];
static Pixmap rt_xpix[2];
static GLXPixmap rt_glxpix;       /* glXCreateGLXPixmap on rt_xpix[0] */
static GLXPixmap rt_cfgpix;       /* glXCreatePixmap on rt_xpix[1] */
static GLXPbuffer rt_pbuf;
static GLXWindow rt_glxwin;       /* glXCreateWindow on rt_win[1] */
static GLXContext rt_gctx[3];
static Font rt_font;
static long rt_xerrors;

static int rt_xerror(Display *d, XErrorEvent *e)
{
    (void)d;
    (void)e;
    rt_xerrors++;
    return 0;
}

static Window rt_make_window(XVisualInfo *vi)
{
    XSetWindowAttributes wa;
    Window root = RootWindow(rt_dpy, vi->screen), w;
    memset(&wa, 0, sizeof wa);
    wa.colormap = XCreateColormap(rt_dpy, root, vi->visual, AllocNone);
    w = XCreateWindow(rt_dpy, root, 0, 0, RT_W, RT_H, 0, vi->depth, InputOutput, vi->visual,
                      CWColormap, &wa);
    XMapWindow(rt_dpy, w);
    return w;
}

static void *rt_glx_context(void) { return (void *)glXGetCurrentContext(); }

static void rt_setup(void)
{
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24,
                   GLX_STENCIL_SIZE, 8, None};
    int cattrs[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT,
                    GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DEPTH_SIZE, 16, None};
    int pattrs[] = {GLX_PBUFFER_WIDTH, 64, GLX_PBUFFER_HEIGHT, 48, None};
    int n = 0;
    GLXFBConfig *cfgs;
    XVisualInfo *cvi;
    rt_init_memory();
    rt_context_id = rt_glx_context;
    rt_dpy = XOpenDisplay(NULL);
    if (!rt_dpy) {
        fprintf(stderr, "fuzz: no X display (DISPLAY unset?)\n");
        exit(3);
    }
    XSetErrorHandler(rt_xerror);
    rt_vi = glXChooseVisual(rt_dpy, DefaultScreen(rt_dpy), attrs);
    cfgs = glXChooseFBConfig(rt_dpy, DefaultScreen(rt_dpy), cattrs, &n);
    if (!rt_vi || !cfgs || n < 1) {
        fprintf(stderr, "fuzz: no GLX visual or config\n");
        exit(3);
    }
    rt_cfg = cfgs[0];
    XFree(cfgs);
    cvi = glXGetVisualFromFBConfig(rt_dpy, rt_cfg);
    rt_win[0] = rt_make_window(rt_vi);
    rt_win[1] = cvi ? rt_make_window(cvi) : rt_win[0];
    rt_xpix[0] = XCreatePixmap(rt_dpy, RootWindow(rt_dpy, rt_vi->screen), RT_W, RT_H, rt_vi->depth);
    rt_xpix[1] = XCreatePixmap(rt_dpy, RootWindow(rt_dpy, rt_vi->screen), RT_W / 2, RT_H,
                               cvi ? cvi->depth : rt_vi->depth);
    rt_glxpix = glXCreateGLXPixmap(rt_dpy, rt_vi, rt_xpix[0]);
    rt_cfgpix = glXCreatePixmap(rt_dpy, rt_cfg, rt_xpix[1], NULL);
    rt_pbuf = glXCreatePbuffer(rt_dpy, rt_cfg, pattrs);
    rt_glxwin = glXCreateWindow(rt_dpy, rt_cfg, rt_win[1], NULL);
    rt_gctx[0] = glXCreateContext(rt_dpy, rt_vi, NULL, True);
    rt_gctx[1] = glXCreateContext(rt_dpy, rt_vi, rt_gctx[0], True);
    rt_gctx[2] = glXCreateNewContext(rt_dpy, rt_cfg, GLX_RGBA_TYPE, rt_gctx[0], True);
    rt_font = XLoadFont(rt_dpy, "fixed");
    if (cvi)
        XFree(cvi);
    XSync(rt_dpy, False);
    if (!rt_gctx[0] || !glXMakeCurrent(rt_dpy, rt_win[0], rt_gctx[0])) {
        fprintf(stderr, "fuzz: no GLX context\n");
        exit(3);
    }
}

/* A drawable: any of those made, None, or a name the server never gave. */
static GLXDrawable rt_drawable(uint64_t *s)
{
    GLXDrawable d[] = {rt_win[0], rt_win[0], rt_win[1], rt_glxwin, rt_glxpix, rt_cfgpix, rt_pbuf,
                       None, (GLXDrawable)0x7FFFFF};
    return d[rt_below(s, sizeof d / sizeof d[0])];
}

static GLXContext rt_context(uint64_t *s)
{
    unsigned k = rt_below(s, 8);
    return k < 7 ? rt_gctx[k % 3] : NULL;
}

static int rt_glx_attr(uint64_t *s)
{
    static const int a[] = {GLX_WIDTH, GLX_HEIGHT, GLX_PRESERVED_CONTENTS, GLX_LARGEST_PBUFFER,
                            GLX_FBCONFIG_ID, GLX_RENDER_TYPE, GLX_SCREEN, GLX_RGBA, GLX_DOUBLEBUFFER,
                            GLX_DEPTH_SIZE, GLX_STENCIL_SIZE, GLX_ACCUM_RED_SIZE, GLX_LEVEL,
                            GLX_VISUAL_ID, GLX_DRAWABLE_TYPE, GLX_X_RENDERABLE, GLX_BUFFER_SIZE,
                            GLX_USE_GL, 0, -1, 0x1234};
    return a[rt_below(s, sizeof a / sizeof a[0])];
}

/* One GLX (or X) call: op selects it, key draws its arguments. */
static void rt_glx(unsigned op, uint64_t key)
{
    uint64_t s = key;
    int iv[4] = {0, 0, 0, 0};
    unsigned int uv = 0;
    switch (op % 14) {
    case 0: case 1: {
        GLXDrawable d = rt_drawable(&s);
        glXMakeCurrent(rt_dpy, d, rt_context(&s));
        break;
    }
    case 2: {
        GLXDrawable d = rt_drawable(&s), r = rt_drawable(&s);
        glXMakeContextCurrent(rt_dpy, d, r, rt_context(&s));
        break;
    }
    case 3: case 4:
        glXSwapBuffers(rt_dpy, rt_below(&s, 2) ? glXGetCurrentDrawable() : rt_drawable(&s));
        break;
    case 5:
        if (rt_below(&s, 2))
            glXWaitGL();
        else
            glXWaitX();
        break;
    case 6:
        glXQueryDrawable(rt_dpy, rt_drawable(&s), rt_glx_attr(&s), &uv);
        break;
    case 7: {
        GLXContext c = rt_context(&s);
        if (c) {
            glXQueryContext(rt_dpy, c, rt_glx_attr(&s), iv);
            glXIsDirect(rt_dpy, c);
        }
        break;
    }
    case 8: {
        int major = 0, minor = 0, ev = 0, er = 0;
        glXQueryVersion(rt_dpy, &major, &minor);
        glXQueryExtension(rt_dpy, &er, &ev);
        glXQueryExtensionsString(rt_dpy, (int)rt_below(&s, 2));
        glXQueryServerString(rt_dpy, 0, (int)rt_below(&s, 4));
        glXGetClientString(rt_dpy, (int)rt_below(&s, 4));
        glXGetCurrentContext();
        glXGetCurrentReadDrawable();
        glXGetCurrentDisplay();
        break;
    }
    case 9:
        glXGetConfig(rt_dpy, rt_vi, rt_glx_attr(&s), iv);
        glXGetFBConfigAttrib(rt_dpy, rt_cfg, rt_glx_attr(&s), iv);
        break;
    case 10: {
        GLXContext a = rt_context(&s), b = rt_context(&s);
        if (a && b && b != glXGetCurrentContext())
            glXCopyContext(rt_dpy, a, b, (unsigned long)rt_next(&s));
        break;
    }
    case 11:
        XResizeWindow(rt_dpy, rt_win[rt_below(&s, 2)], 1 + rt_below(&s, 2 * RT_W),
                      1 + rt_below(&s, 2 * RT_H));
        XSync(rt_dpy, False);
        break;
    case 12:
        if (rt_below(&s, 2)) {
            int pattrs[] = {GLX_PBUFFER_WIDTH, 1 + (int)rt_below(&s, 200), GLX_PBUFFER_HEIGHT,
                            1 + (int)rt_below(&s, 200), None};
            glXDestroyPbuffer(rt_dpy, rt_pbuf);
            rt_pbuf = glXCreatePbuffer(rt_dpy, rt_cfg, pattrs);
        } else {
            glXDestroyGLXPixmap(rt_dpy, rt_glxpix);
            rt_glxpix = glXCreateGLXPixmap(rt_dpy, rt_vi, rt_xpix[0]);
        }
        break;
    default:
        if (rt_font)
            glXUseXFont(rt_font, (int)rt_below(&s, 128), (int)rt_below(&s, 96),
                        (int)rt_below(&s, 64) + 1);
        break;
    }
    XSync(rt_dpy, False);
    rt_sync_compile();
    rt_arrays_ok();
}

static int rt_finish(void)
{
    glFinish();
    glXMakeCurrent(rt_dpy, None, NULL);
    for (int i = 0; i < 3; i++)
        if (rt_gctx[i])
            glXDestroyContext(rt_dpy, rt_gctx[i]);
    XSync(rt_dpy, False);
    XCloseDisplay(rt_dpy);
    fprintf(stderr, "fuzz: finished, %ld X errors\n", rt_xerrors);
    return 0;
}

#endif
