/* soak: 8 OSMesa contexts drawn by 8 threads for a given time, each frame checked byte for byte
 * against the same frame drawn by one thread (issue 12). Contexts share one display list and one
 * texture (OSMesaCreateContextExt's sharelist) and make their own lists and textures in that
 * share group every frame; they are made current and released, switched to directly (the old one
 * released by making the next current), and they migrate: a free context goes to whichever thread
 * takes it next. Now and then a thread destroys a context and makes a new one in its place,
 * sharing with the first context, which the main thread has current all along (so
 * OSMesaGetColorBuffer and OSMesaGetDepthBuffer of it from a worker must fail: luz does not
 * read a context that another thread is drawing with).
 *
 * Usage: soak SECONDS. Prints one line per context (frames checked), the totals, and ends with
 * `soak: N frames checked, N make-current, N failures`; exit status 0 only with no failure.
 * A frame's picture depends only on (context, frame mod VARIANTS): each frame sets every state it
 * uses. The reference frames are drawn first, by the main thread alone.
 */
#define _GNU_SOURCE
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "soak_common.h"

#define CONTEXTS 8
#define THREADS 8
#define VARIANTS 12
#define W 160
#define H 144
#define FRAME_BYTES ((size_t)W * H * 4)
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static OSMesaContext root;        /* the share group's first context, never destroyed */
static GLuint sphere_list, shared_tex;
static GLubyte *reference[CONTEXTS][VARIANTS];

/* The soak's contexts: a free list of context slots, taken and given back under `pool_lock`. */
struct slot {
    OSMesaContext ctx;
    GLubyte *buf;
    long frame;                   /* the next frame to draw */
    long checked;
};
static struct slot slots[CONTEXTS];
static int free_slots[CONTEXTS], n_free;
static pthread_mutex_t pool_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_mutex_t count_lock = PTHREAD_MUTEX_INITIALIZER;
static long make_currents, recreated;
static double deadline;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static void count(long *what, long n)
{
    pthread_mutex_lock(&count_lock);
    *what += n;
    pthread_mutex_unlock(&count_lock);
}

/* A lit, textured sphere with normals and texture coordinates, compiled into the shared list. */
static void compile_sphere(void)
{
    int i, j;
    sphere_list = glGenLists(1);
    glNewList(sphere_list, GL_COMPILE);
    for (j = 0; j < 12; j++) {
        double a0 = M_PI * (j / 12.0 - 0.5), a1 = M_PI * ((j + 1) / 12.0 - 0.5);
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= 20; i++) {
            double b = 2 * M_PI * i / 20.0;
            double x0 = cos(a0) * cos(b), y0 = sin(a0), z0 = cos(a0) * sin(b);
            double x1 = cos(a1) * cos(b), y1 = sin(a1), z1 = cos(a1) * sin(b);
            glNormal3d(x1, y1, z1);
            glTexCoord2d(i / 20.0 * 2, (j + 1) / 12.0);
            glVertex3d(x1, y1, z1);
            glNormal3d(x0, y0, z0);
            glTexCoord2d(i / 20.0 * 2, j / 12.0);
            glVertex3d(x0, y0, z0);
        }
        glEnd();
    }
    glEndList();
}

static void make_shared_texture(void)
{
    GLubyte texels[16 * 16 * 4];
    int i;
    /* Rings about the centre, in three colours. */
    for (i = 0; i < 16 * 16; i++) {
        int dx = i % 16 - 8, dy = i / 16 - 8, ring = (dx * dx + dy * dy) / 12 % 3;
        GLubyte rgb[3][3] = {{240, 210, 60}, {30, 90, 200}, {200, 60, 120}};
        memcpy(&texels[i * 4], rgb[ring], 3);
        texels[i * 4 + 3] = 255;
    }
    glGenTextures(1, &shared_tex);
    glBindTexture(GL_TEXTURE_2D, shared_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glBindTexture(GL_TEXTURE_2D, 0);
}

/* Frame v of context c, on the current context: sets every state it uses. */
static void draw_frame(int c, int v)
{
    GLfloat pos[4] = {1.0f, 1.5f, 2.0f, 0.0f};
    GLfloat diffuse[4] = {0.5f + 0.06f * c, 0.8f, 1.0f - 0.05f * v, 1.0f};
    GLfloat spec[4] = {1, 1, 1, 1};
    GLubyte texels[4 * 4 * 2], region[32 * 32 * 4];
    GLuint tex, list;
    int i;

    glViewport(0, 0, W, H);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_TEXTURE_2D);
    glPixelZoom(1, 1);
    glClearColor(0.1f * (c % 4), 0.04f * v, 0.3f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* The shared sphere: lit, textured with the shared texture, depth-tested. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.9, 0.9, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f + v);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glTranslatef(0.2f * (c % 3) - 0.2f, 0, -5);
    glRotatef(17.0f * v + 41.0f * c, 0.3f, 1.0f, 0.2f);
    glScalef(1.6f, 1.6f, 1.6f);
    glBindTexture(GL_TEXTURE_2D, shared_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glCallList(sphere_list);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);

    /* A texture and a list of this frame's own, made and deleted in the share group. */
    for (i = 0; i < 4 * 4 * 2; i += 2) {
        texels[i] = (GLubyte)(37 * c + 53 * v + 11 * i);
        texels[i + 1] = (GLubyte)(120 + 8 * i);
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 4, 4, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, texels);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0);
    glVertex3f(-0.95f, -0.85f, -2.5f);
    glTexCoord2f(1, 0);
    glVertex3f(-0.2f, -0.8f, -2.5f);
    glTexCoord2f(0.5f, 1);
    glVertex3f(-0.6f, -0.1f, -2.5f);
    glEnd();
    glEndList();
    glLoadIdentity();
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    glCallList(list);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glDeleteLists(list, 1);
    glDeleteTextures(1, &tex);

    /* Stencil: a quad marks the stencil, a second one draws only where it is marked. */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glRectf(100, 10, 150 - v, 60);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.3f + 0.05f * c, 0.1f);
    glRectf(90 + c, 20, 140, 70);
    glDisable(GL_STENCIL_TEST);

    /* Pixel operations: read a region back, draw it zoomed elsewhere, copy another. */
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glReadPixels(40 + v, 40, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, region);
    glRasterPos2i(4, H - 40);
    glPixelZoom(1.0f, 1.0f + 0.02f * c);
    glDrawPixels(32, 32, GL_RGBA, GL_UNSIGNED_BYTE, region);
    glPixelZoom(1, 1);
    glRasterPos2i(W - 36, H - 36);
    glCopyPixels(60, 50, 30, 30, GL_COLOR);
    glFinish();
}

static int current_ok(OSMesaContext c, GLubyte *buf)
{
    return OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H);
}

static void give_back(int s)
{
    pthread_mutex_lock(&pool_lock);
    free_slots[n_free++] = s;
    pthread_mutex_unlock(&pool_lock);
}

/* Takes a free slot, or -1 when the time is up. While every slot is taken, the slot this thread
 * has current (*held) is released and given back first, so that threads never all wait. */
static int take_slot(unsigned *seed, int *held)
{
    for (;;) {
        pthread_mutex_lock(&pool_lock);
        if (n_free > 0) {
            int k = rand_r(seed) % n_free;
            int s = free_slots[k];
            free_slots[k] = free_slots[--n_free];
            pthread_mutex_unlock(&pool_lock);
            return s;
        }
        pthread_mutex_unlock(&pool_lock);
        if (*held >= 0) {
            if (!OSMesaMakeCurrent(NULL, NULL, 0, 0, 0))
                fail("OSMesaMakeCurrent(NULL)", *held, slots[*held].frame);
            give_back(*held);
            *held = -1;
        }
        if (now() > deadline)
            return -1;
        sched_yield();
    }
}

/* Draws the slot's next frame on the current context and checks it against the reference. */
static void draw_and_check(int s)
{
    struct slot *sl = &slots[s];
    int v = (int)(sl->frame % VARIANTS);
    GLenum e;
    draw_frame(s, v);
    if ((e = glGetError()) != GL_NO_ERROR) {
        char what[64];
        snprintf(what, sizeof what, "GL error 0x%x", e);
        fail(what, s, sl->frame);
    }
    if (memcmp(sl->buf, reference[s][v], FRAME_BYTES) != 0)
        fail("image differs from the single-threaded frame", s, sl->frame);
    sl->frame++;
    sl->checked++;
}

static void *worker(void *arg)
{
    unsigned seed = (unsigned)(size_t)arg * 7919u + 17u;
    int held = -1;                /* the slot this thread has current, if any */
    while (now() < deadline) {
        int s = take_slot(&seed, &held);
        if (s < 0)
            break;
        if (rand_r(&seed) % 40 == 0) {
            /* Replace the context with a new one in the share group (root may be current in
             * another thread meanwhile). */
            OSMesaContext fresh = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, root);
            if (!fresh) {
                fail("OSMesaCreateContextExt with a shared list", s, slots[s].frame);
            } else {
                OSMesaDestroyContext(slots[s].ctx);
                slots[s].ctx = fresh;
                count(&recreated, 1);
            }
        }
        /* Making it current releases the context this thread held (if any), which goes back. */
        if (!current_ok(slots[s].ctx, slots[s].buf)) {
            fail("OSMesaMakeCurrent of a free context", s, slots[s].frame);
            give_back(s);
            continue;
        }
        count(&make_currents, 1);
        if (rand_r(&seed) % 8 == 0) {
            /* The root is current in the main thread: luz refuses to read its buffers here. */
            GLint w = -1, h = -1, f = -1;
            void *p = NULL;
            if (OSMesaGetColorBuffer(root, &w, &h, &f, &p) || OSMesaGetDepthBuffer(root, &w, &h, &f, &p))
                fail("a buffer of a context current in another thread was handed out", s, slots[s].frame);
        }
        if (held >= 0)
            give_back(held);
        held = s;
        draw_and_check(s);
        if (rand_r(&seed) % 3 == 0)
            draw_and_check(s);
        if (rand_r(&seed) % 2 == 0) {
            /* Release explicitly (else the next make-current releases it). */
            if (!OSMesaMakeCurrent(NULL, NULL, 0, 0, 0))
                fail("OSMesaMakeCurrent(NULL)", s, slots[s].frame);
            if (OSMesaGetCurrentContext() != NULL)
                fail("a context is still current after release", s, slots[s].frame);
            give_back(s);
            held = -1;
        }
    }
    if (held >= 0) {
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        give_back(held);
    }
    return NULL;
}

int main(int argc, char **argv)
{
    double seconds = argc > 1 ? atof(argv[1]) : 20;
    static GLubyte root_buf[FRAME_BYTES];
    pthread_t th[THREADS];
    long frames = 0;
    int c, v, t;

    failures_program = "soak (context, frame)";
    root = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!root || !OSMesaMakeCurrent(root, root_buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "soak: no root context\n");
        return 2;
    }
    compile_sphere();
    make_shared_texture();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);

    /* The reference: every context's frames, drawn by this thread alone. */
    for (c = 0; c < CONTEXTS; c++) {
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, root);
        for (v = 0; v < VARIANTS; v++) {
            reference[c][v] = calloc(1, FRAME_BYTES);
            if (!ctx || !reference[c][v] || !current_ok(ctx, reference[c][v])) {
                fprintf(stderr, "soak: reference context failed\n");
                return 2;
            }
            draw_frame(c, v);
        }
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
    for (c = 0; c < CONTEXTS; c++) {
        slots[c].ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, root);
        slots[c].buf = calloc(1, FRAME_BYTES);
        if (!slots[c].ctx || !slots[c].buf)
            return 2;
        free_slots[n_free++] = c;
    }
    /* The root stays current in this thread: the workers' new contexts share with a context
     * current in another thread. */
    if (!current_ok(root, root_buf))
        return 2;
    deadline = now() + seconds;
    for (t = 0; t < THREADS; t++)
        pthread_create(&th[t], NULL, worker, (void *)(size_t)t);
    for (t = 0; t < THREADS; t++)
        pthread_join(th[t], NULL);
    for (c = 0; c < CONTEXTS; c++) {
        printf("context %d: %ld frames checked\n", c, slots[c].checked);
        frames += slots[c].checked;
        if (slots[c].checked == 0)
            fail("no frame drawn", c, 0);
        OSMesaDestroyContext(slots[c].ctx);
    }
    printf("contexts recreated: %ld\n", recreated);
    printf("soak: %ld frames checked, %ld make-current, %ld failures\n", frames, make_currents, failures);
    OSMesaDestroyContext(root);
    return failures == 0 ? 0 : 1;
}
