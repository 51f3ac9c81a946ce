/* race_glx: THREADS threads race glXMakeCurrent on one GLX context and one window, ROUNDS times
 * (issue 12; GLX 1.4 section 3.3.7: a context current to another thread is BadAccess). Each
 * round all threads pass a barrier and call glXMakeCurrent at once: exactly one may win, every
 * loser gets False and one BadAccess through the program's error handler. The winner clears to
 * its colour, reads a pixel back, checks it, and releases the context.
 *
 * Usage: race_glx THREADS ROUNDS (needs DISPLAY). Prints `race_glx THREADS: N rounds, N
 * BadAccess, N failures`; exit status 0 only with no failure.
 */
#define _GNU_SOURCE
#include <GL/glx.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include "soak_common.h"


static Display *dpy;
static Window win;
static GLXContext ctx;
static int threads, rounds, wins;
static long bad_access, other_errors;
static pthread_barrier_t barrier;

static int on_error(Display *d, XErrorEvent *e)
{
    (void)d;
    if (e->error_code == BadAccess)
        __atomic_add_fetch(&bad_access, 1, __ATOMIC_SEQ_CST);
    else
        __atomic_add_fetch(&other_errors, 1, __ATOMIC_SEQ_CST);
    return 0;
}

static void *racer(void *arg)
{
    int id = (int)(size_t)arg, r;
    for (r = 0; r < rounds; r++) {
        int won;
        pthread_barrier_wait(&barrier);
        won = glXMakeCurrent(dpy, win, ctx);
        if (won)
            __atomic_add_fetch(&wins, 1, __ATOMIC_SEQ_CST);
        if (won != (glXGetCurrentContext() == ctx))
            fail("glXGetCurrentContext disagrees with glXMakeCurrent", id, r);
        pthread_barrier_wait(&barrier);
        if (won) {
            GLubyte px[4] = {0, 0, 0, 0};
            glClearColor(id / 255.0f, 0.5f, (r & 255) / 255.0f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            if (px[0] != id || px[2] != (r & 255))
                fail("the winner read back another colour", id, r);
            if (glGetError() != GL_NO_ERROR)
                fail("GL error", id, r);
            if (!glXMakeCurrent(dpy, None, NULL))
                fail("release", id, r);
        }
        pthread_barrier_wait(&barrier);
        if (id == 0) {
            if (wins != 1) {
                char what[64];
                snprintf(what, sizeof what, "%d threads won the round", wins);
                fail(what, id, r);
            }
            wins = 0;
        }
    }
    return NULL;
}

int main(int argc, char **argv)
{
    pthread_t th[MAX_THREADS];
    int attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
    XSetWindowAttributes swa;
    XVisualInfo *vi;
    int t;
    if (!race_args(argc, argv, "race_glx", 500, &threads, &rounds))
        return 2;
    failures_program = "race_glx (thread, round)";
    XInitThreads();
    dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "race_glx: no display\n");
        return 2;
    }
    XSetErrorHandler(on_error);
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi)
        return 2;
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    swa.border_pixel = 0;
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 32, 32, 0, vi->depth, InputOutput,
                        vi->visual, CWColormap | CWBorderPixel, &swa);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx)
        return 2;
    XSync(dpy, False);
    pthread_barrier_init(&barrier, NULL, threads);
    for (t = 0; t < threads; t++)
        pthread_create(&th[t], NULL, racer, (void *)(size_t)t);
    for (t = 0; t < threads; t++)
        pthread_join(th[t], NULL);
    XSync(dpy, False);
    if (bad_access != (long)rounds * (threads - 1)) {
        fprintf(stderr, "race_glx: FAIL %ld BadAccess, expected %ld\n", bad_access, (long)rounds * (threads - 1));
        failures++;
    }
    if (other_errors) {
        fprintf(stderr, "race_glx: FAIL %ld other X errors\n", other_errors);
        failures++;
    }
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    printf("race_glx %d: %d rounds, %ld BadAccess, %ld failures\n", threads, rounds, bad_access, failures);
    return failures == 0 ? 0 : 1;
}
