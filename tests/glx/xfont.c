/* xfont: glXUseXFont (GLX 1.4 section 3.3.11) as a program sees it, printed one fact a line so
 * that luz's output can be compared with Mesa's, and the drawn text written as a PPM image
 * (`xfont OUT.ppm`) for the image rule of tests/README.md.
 * Checks: no current context (nothing made); the "fixed" font's 256 glyphs as lists, drawn with
 * glRasterPos2i + glCallLists while the client's unpack state is far from the defaults (it must
 * come back unchanged, and the lists must not depend on it); the raster position each string
 * leaves (xmove of present, absent and out-of-range glyphs); a bad font (BadFont through the X
 * error handler, no list, no GL error); a second font and a two-byte font when the server has
 * them (xfonts-base). */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 320
#define H 112

static int last_error, error_count;
static int handler(Display *d, XErrorEvent *e)
{
    (void)d;
    last_error = e->error_code;
    error_count++;
    return 0;
}

static void unpack_state(const char *when)
{
    static const GLenum p[] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,  GL_UNPACK_ROW_LENGTH,
                               GL_UNPACK_SKIP_ROWS,  GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT};
    printf("unpack %s:", when);
    for (int i = 0; i < 6; i++) {
        GLint v = -1;
        glGetIntegerv(p[i], &v);
        printf(" %d", v);
    }
    printf("\n");
}

static void raster(const char *what)
{
    GLfloat r[4];
    GLboolean valid;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, r);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    printf("raster after %s: %g %g valid %d\n", what, r[0], r[1], valid);
}

/* The metrics of glyph c of a font (linear or two-byte), NULL outside its ranges. */
static XCharStruct *glyph(XFontStruct *f, unsigned c)
{
    unsigned cols = f->max_char_or_byte2 - f->min_char_or_byte2 + 1, i;
    if (f->min_byte1 == f->max_byte1) {
        if (c < f->min_char_or_byte2 || c > f->max_char_or_byte2)
            return NULL;
        i = c - f->min_char_or_byte2;
    } else {
        unsigned b1 = c >> 8, b2 = c & 0xff;
        if (b1 < f->min_byte1 || b1 > f->max_byte1 || b2 < f->min_char_or_byte2 || b2 > f->max_char_or_byte2)
            return NULL;
        i = (b1 - f->min_byte1) * cols + b2 - f->min_char_or_byte2;
    }
    return f->per_char ? &f->per_char[i] : &f->min_bounds;
}

static int has_ink(XFontStruct *f, unsigned c)
{
    XCharStruct *g = glyph(f, c);
    return g && g->rbearing > g->lbearing && g->ascent + g->descent > 0;
}

static int advance(XFontStruct *f, unsigned c)
{
    XCharStruct *g = glyph(f, c);
    return g ? g->width : f->max_bounds.width;
}

static void spec_raster(const char *what, int want)
{
    GLfloat r[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, r);
    printf("spec %s got %g want %d\n", what, r[0], want);
}

static void font_facts(const char *name, XFontStruct *f)
{
    if (!f) {
        printf("font %s: missing\n", name);
        return;
    }
    printf("font %s: chars %u..%u byte1 %u..%u ascent %d descent %d max width %d\n", name, f->min_char_or_byte2,
           f->max_char_or_byte2, f->min_byte1, f->max_byte1, f->ascent, f->descent, f->max_bounds.width);
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "xfont.ppm";
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) {
        printf("no display\n");
        return 1;
    }
    XSetErrorHandler(handler);
    XFontStruct *fixed = XLoadQueryFont(dpy, "fixed");
    XFontStruct *bold = XLoadQueryFont(dpy, "-misc-fixed-bold-r-normal--15-140-75-75-c-90-iso8859-1");
    XFontStruct *kanji = XLoadQueryFont(dpy, "-misc-fixed-medium-r-normal--14-*-*-*-*-*-jisx0208.1983-0");
    font_facts("fixed", fixed);
    font_facts("9x15bold", bold);
    font_facts("k14", kanji);
    if (!fixed)
        return 1;

    /* No current context: ignored (checked below with glIsList). */
    glXUseXFont(fixed->fid, 32, 96, 500);

    int attrs[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DOUBLEBUFFER, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) {
        printf("no visual\n");
        return 1;
    }
    XSetWindowAttributes a;
    a.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    a.border_pixel = 0;
    a.background_pixmap = None;
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBorderPixel | CWBackPixmap, &a);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx || !glXMakeCurrent(dpy, win, ctx)) {
        printf("no context\n");
        return 1;
    }
    printf("list made without a context: %d\n", glIsList(500));

    /* The client's unpack state, far from the defaults: glXUseXFont must restore it, and the
     * lists it makes must not depend on it. */
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    unpack_state("before");
    glXUseXFont(fixed->fid, 0, 256, 1000);
    unpack_state("after");
    printf("spec gl error after glXUseXFont got 0x%x want 0x0\n", glGetError());
    printf("fixed lists: %d %d %d %d\n", glIsList(999), glIsList(1000), glIsList(1255), glIsList(1256));
    /* Glyphs 250..269: 256 and up are outside the font's range. */
    glXUseXFont(fixed->fid, 250, 20, 1300);
    glGetError();
    printf("range lists: %d %d\n", glIsList(1300), glIsList(1319));

    XSync(dpy, False);
    error_count = last_error = 0;
    glXUseXFont((Font)0x7ffffff0, 0, 10, 2000);
    XSync(dpy, False);
    printf("bad font: list %d, gl error 0x%x\n", glIsList(2000), glGetError());
    printf("spec bad font X errors got %d,%d want 1,%d\n", error_count, last_error, BadFont);
    unpack_state("after bad font");

    if (bold)
        glXUseXFont(bold->fid, 0, 256, 3000);
    if (kanji)
        glXUseXFont(kanji->fid, 0x2420, 0x60, 4000);
    glGetError();

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* The image holds glyphs with ink only: Mesa 22 compiles no list for a glyph without ink
     * (its glBitmap(0, 0, .., NULL) fails with GL_OUT_OF_MEMORY in a list), so its spaces do
     * not advance; those advances are checked against the font's metrics below instead. */
    GLubyte inked[256];
    int n = 0;
    for (int c = 0; c < 256; c++)
        if (has_ink(fixed, c))
            inked[n++] = (GLubyte)c;
    glColor3f(1.0f, 1.0f, 0.0f);
    glListBase(1000);
    for (int row = 0; row * 52 < n; row++) {
        int k = n - row * 52 < 52 ? n - row * 52 : 52;
        glRasterPos2i(2, 100 - 14 * row);
        glCallLists(k, GL_UNSIGNED_BYTE, inked + row * 52);
        char what[32];
        snprintf(what, sizeof what, "fixed row %d", row);
        raster(what);
    }
    if (bold) {
        static const char b[] = "Bold9x15:Wq,gjy";
        glColor3f(1.0f, 0.5f, 0.5f);
        glRasterPos2i(90, 44);
        glListBase(3000);
        glCallLists((GLsizei)strlen(b), GL_UNSIGNED_BYTE, b);
        raster("bold");
    }
    if (kanji) {
        glColor3f(0.5f, 1.0f, 0.5f);
        glRasterPos2i(3, 24);
        glListBase(4000);
        GLubyte k[16];
        int m = 0;
        for (int i = 1; i < 0x60 && m < 16; i += 5)
            if (has_ink(kanji, 0x2420 + i))
                k[m++] = (GLubyte)i;
        glCallLists(m, GL_UNSIGNED_BYTE, k);
        raster("kanji");
    }
    /* Past the right edge: the raster position stays valid, glyphs are clipped. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(300, 44);
    glListBase(1000);
    glCallLists(6, GL_UNSIGNED_BYTE, "edge!!");
    raster("edge");
    printf("drawing: error 0x%x\n", glGetError());

    static unsigned char pixels[W * H * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    FILE *f = fopen(out, "wb");
    if (!f)
        return 1;
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int y = H - 1; y >= 0; y--)
        fwrite(pixels + (size_t)y * W * 3, 1, W * 3, f);
    fclose(f);
    int lit = 0;
    for (int i = 0; i < W * H; i++)
        lit += pixels[3 * i] > 128 || pixels[3 * i + 1] > 128;
    printf("lit pixels: %d\n", lit);

    /* Advances by the spec (xmove = the glyph's width; max_bounds for glyphs outside the font),
     * luz only: `spec NAME got X want Y`. */
    glRasterPos2i(10, 2);
    glCallLists(3, GL_UNSIGNED_BYTE, "   ");
    spec_raster("three spaces", 10 + 3 * advance(fixed, ' '));
    GLubyte absent[4] = {128, 140, 159, 160};
    glRasterPos2i(10, 2);
    glCallLists(4, GL_UNSIGNED_BYTE, absent);
    spec_raster("absent 128 140 159 160",
                10 + advance(fixed, 128) + advance(fixed, 140) + advance(fixed, 159) + advance(fixed, 160));
    glRasterPos2i(10, 2);
    glListBase(1300);
    GLubyte range[20];
    for (int i = 0; i < 20; i++)
        range[i] = (GLubyte)i;
    glCallLists(20, GL_UNSIGNED_BYTE, range);
    int want = 10;
    for (int c = 250; c < 270; c++)
        want += advance(fixed, c);
    spec_raster("glyphs 250..269", want);
    glListBase(1000);

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    printf("done\n");
    return 0;
}
