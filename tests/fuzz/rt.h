/* rt.h: the run-time half of the GL fuzzer, shared by the driver (fuzz.c) and by every program it
 * prints with --emit-c (which embeds this file whole, so a reduced program is standalone).
 *
 * In: a key (64 bits) per call, from which every value a call draws is generated (splitmix64);
 * the GL state, read back with glGet* where a buffer must be sized from it. Out: GL calls whose
 * pointers are always valid for what the call may read or write, so that a crash is the library's
 * fault and never the driver's:
 *   - pixel rectangles are sized by the current pack/unpack state (OpenGL 1.5 section 3.6.3,
 *     4.3.2); a size above RT_CAP passes NULL where the API allows it (texture images) or shrinks
 *     the call (halving its largest dimension, then width 0), or skips it where neither is possible;
 *   - vertex arrays point into rt_arr (or are small offsets into a bound buffer object); a draw is
 *     skipped when an enabled client array points anywhere else (a deleted buffer object turns an
 *     offset into a wild pointer, by the specification's rules, section 2.9);
 *   - display lists: rt keeps the call graph of the lists it compiled and the cost of each (calls
 *     made while compiling, weighted by the vertices and pixels they touch). A glCallList(s) whose
 *     cost with nesting up to MAX_LIST_NESTING (64, section 5.4) would exceed RT_LIST_COST, or that
 *     would push the run's total past RT_TOTAL_COST, is skipped: random lists calling each other
 *     build exponential towers that no implementation finishes in 10 s. glCallLists compiled into
 *     a list (or made while some list sets GL_LIST_BASE, or inside glBegin/glEnd where the base
 *     cannot be read) counts each name as the costliest list;
 *   - work caps: a draw (glMultiDraw* included, over all its primitives) uses at most RT_ARR_VERTS
 *     vertices, evaluator meshes at most 1024 steps a side.
 * Cost units: a call is 1, a vertex 1/2 (it may cover the whole window), 256 pixels of a rectangle 1.
 * Invariant: nothing here depends on anything but the key and the GL state, so the driver and an
 * emitted program make exactly the same calls.
 */
#ifndef LUZ_FUZZ_RT_H
#define LUZ_FUZZ_RT_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Bumped whenever a key draws other values or rt makes other calls: programs printed by --emit-c
 * check it, since their meaning is the values drawn. */
#define RT_GENERATION 5
/* A program made for generation n builds only against it (a C99 static assertion). */
#define RT_REQUIRE_GENERATION(n) typedef char rt_generation_is_##n[(n) == RT_GENERATION ? 1 : -1]

#define RT_CAP ((size_t)64 << 20)
#define RT_ARR_VERTS 16384
#define RT_ARR_STRIDE_MAX 256
#define RT_ARR_OFFS ((size_t)1 << 20) /* array pointers are rt_arr + [0, RT_ARR_OFFS) */
#define RT_ARR_BYTES (RT_ARR_OFFS + (size_t)RT_ARR_VERTS * RT_ARR_STRIDE_MAX + 65536)
#define RT_LIST_COST 2000.0
#define RT_TOTAL_COST 100000.0
#define RT_FEEDBACK_MAX 65536
#define RT_NAMES_MAX 4096

static unsigned char *rt_buf;    /* RT_CAP + 64 KiB: data read or written by one call */
static unsigned char *rt_arr;    /* vertex array memory, alive for the whole run */
static GLfloat rt_feedback[RT_FEEDBACK_MAX];
static GLuint rt_select[RT_FEEDBACK_MAX];
static double rt_total;          /* cost spent so far (calls, vertices, pixels) */
#define RT_CONTEXTS 8
static void *(*rt_context_id)(void); /* the current context, set by rt_setup */

/* ---- random values ---- */

static uint64_t rt_next(uint64_t *s)
{
    uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static uint64_t rt_key(uint64_t seed, uint64_t index)
{
    uint64_t s = seed * 0xD1B54A32D192ED03ULL + index;
    rt_next(&s);
    return rt_next(&s) ^ index;
}

static unsigned rt_below(uint64_t *s, unsigned n) { return n ? (unsigned)(rt_next(s) % n) : 0; }

/* A real of any kind: small ranges mostly, then the extremes. */
static double rt_real(uint64_t *s)
{
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 255.0, 256.0, 65536.0, 1e15,
                                     1e30, -1e30, 1e-30, FLT_MAX, -FLT_MAX, 3e38, 1e300, -1e300};
    unsigned k = rt_below(s, 100);
    if (k < 45)
        return (double)(int64_t)(rt_next(s) % 4001 - 2000) / 1000.0;
    if (k < 60)
        return (double)(rt_next(s) % 1001) / 1000.0;
    if (k < 72)
        return (double)(int)(rt_next(s) % 17) - 4.0;
    if (k < 78)
        return (double)(int64_t)(rt_next(s) % 2001 - 1000);
    if (k < 81)
        return NAN;
    if (k < 83)
        return INFINITY;
    if (k < 85)
        return -INFINITY;
    return special[rt_below(s, sizeof special / sizeof special[0])];
}

/* An integer of any kind. */
static int32_t rt_int(uint64_t *s)
{
    static const int32_t special[] = {0, -1, 1, INT_MAX, INT_MIN, 255, 256, 65535, 65536, -65536,
                                      0x7FFF, -0x8000, 1 << 24, 1 << 30};
    unsigned k = rt_below(s, 100);
    if (k < 40)
        return (int32_t)(rt_next(s) % 9);
    if (k < 60)
        return (int32_t)(rt_next(s) % 257);
    if (k < 68)
        return (int32_t)(rt_next(s) % 4097) - 2048;
    if (k < 75)
        return (int32_t)(uint32_t)rt_next(s);
    return special[rt_below(s, sizeof special / sizeof special[0])];
}

/* A zeroed scratch area of 512 bytes, rotating over 8 slots so that one call can take several. */
static void *rt_scratch(void)
{
    static unsigned char slots[8][512];
    static unsigned next;
    void *p = slots[next++ % 8];
    memset(p, 0, sizeof slots[0]);
    return p;
}

/* NAME(key, n): n values of T (at most 512 bytes of them) drawn by EXPR from the stream s. */
#define RT_VEC(NAME, T, EXPR)                                                  \
    static const T *NAME(uint64_t key, unsigned n)                          \
    {                                                                         \
        uint64_t s = key;                                                     \
        T *v = (T *)rt_scratch();                                             \
        for (unsigned i = 0; i < n && i * sizeof(T) < 512; i++)               \
            v[i] = (T)(EXPR);                                                 \
        return v;                                                             \
    }
RT_VEC(rt_fv, GLfloat, rt_real(&s))
RT_VEC(rt_dv, GLdouble, rt_real(&s))
RT_VEC(rt_iv, GLint, rt_int(&s))
RT_VEC(rt_uiv, GLuint, (uint32_t)rt_int(&s))
RT_VEC(rt_sv, GLshort, rt_int(&s))
RT_VEC(rt_usv, GLushort, rt_int(&s))
RT_VEC(rt_bv, GLbyte, rt_int(&s))
RT_VEC(rt_ubv, GLubyte, rt_int(&s))

/* Fills n bytes of rt_buf from key: random bytes, or small floats half of the time. */
static void rt_fill(uint64_t key, size_t n)
{
    uint64_t s = key;
    if (n > RT_CAP)
        n = RT_CAP;
    if (rt_next(&s) & 1) {
        for (size_t i = 0; i + 8 <= n + 7; i += 8) {
            uint64_t v = rt_next(&s);
            memcpy(rt_buf + i, &v, 8);
        }
    } else {
        for (size_t i = 0; i < n; i += 4) {
            float f = (float)((double)(rt_next(&s) % 2001) / 1000.0 - 1.0);
            memcpy(rt_buf + i, &f, 4);
        }
    }
}

/* Cost bookkeeping: every call ticks; lists being compiled add it to their own cost. */
static void rt_cost(double w);
static void rt_refresh_store(void);
static void rt_tick(void)
{
    rt_cost(1.0);
    rt_refresh_store();
}

/* ---- set-up ---- */

static void rt_init_memory(void)
{
    uint64_t s = 0x5EEDULL;
    rt_buf = (unsigned char *)calloc(RT_CAP + 65536, 1);
    rt_arr = (unsigned char *)calloc(RT_ARR_BYTES + 65536, 1);
    if (!rt_buf || !rt_arr) {
        fprintf(stderr, "fuzz: no memory for the buffers\n");
        exit(3);
    }
    /* small floats (vertex-like) in the first half of each MiB, random bytes in the second */
    for (size_t i = 0; i + 8 <= RT_ARR_BYTES; i += 8) {
        if ((i >> 19) % 2 == 0) {
            float f[2];
            f[0] = (float)((double)(rt_next(&s) % 2001) / 1000.0 - 1.0);
            f[1] = (float)((double)(rt_next(&s) % 2001) / 1000.0 - 1.0);
            memcpy(rt_arr + i, f, 8);
            continue;
        }
        uint64_t v = rt_next(&s);
        memcpy(rt_arr + i, &v, 8);
    }
}

/* glGetIntegerv that leaves *v as it was when the query fails (inside glBegin/glEnd, no context). */
static GLint rt_geti(GLenum pname, GLint fallback)
{
    GLint v[16];
    v[0] = fallback;
    glGetIntegerv(pname, v);
    return v[0];
}

/* Whether the query answers, for state that may hold any value (asked twice, with two fallbacks). */
static int rt_geti_ok(GLenum pname, GLint *v)
{
    GLint a = rt_geti(pname, 0), b = rt_geti(pname, 1);
    *v = a;
    return a == b;
}

/* ---- pixel rectangles ---- */

typedef struct {
    GLint row_length, skip_rows, skip_pixels, alignment, image_height, skip_images;
} rt_store;

/* The pixel store of the current context, as last read outside glBegin/glEnd (where glGet
 * answers); one copy per context, keyed by rt_context_id(), since each context has its own. */
static rt_store rt_store_of(int pack)
{
    enum { CONTEXTS = 8 };
    static void *ids[CONTEXTS];
    static rt_store last[CONTEXTS][2];
    static int used;
    void *id = rt_context_id ? rt_context_id() : NULL;
    int c = 0;
    while (c < used && ids[c] != id)
        c++;
    if (c == used) {
        c = used < CONTEXTS ? used++ : CONTEXTS - 1;
        ids[c] = id;
        for (int p = 0; p < 2; p++)
            last[c][p] = (rt_store){0, 0, 0, 4, 0, 0};
    }
    rt_store *l = &last[c][pack ? 1 : 0];
    rt_store st;
    st.row_length = rt_geti(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, l->row_length);
    st.skip_rows = rt_geti(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, l->skip_rows);
    st.skip_pixels = rt_geti(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, l->skip_pixels);
    st.alignment = rt_geti(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, l->alignment);
    st.image_height = rt_geti(pack ? GL_PACK_IMAGE_HEIGHT : GL_UNPACK_IMAGE_HEIGHT, l->image_height);
    st.skip_images = rt_geti(pack ? GL_PACK_SKIP_IMAGES : GL_UNPACK_SKIP_IMAGES, l->skip_images);
    *l = st;
    return st;
}

static double rt_nonneg(GLint v) { return v > 0 ? (double)v : 0.0; }

/* Bytes a w x h x d rectangle of format/type takes in client memory under the pack (pack != 0)
 * or unpack state, over-estimated a little (never under). Unknown formats and types count as 4
 * components of 8 bytes. As a double, so that absurd sizes compare with RT_CAP without wrapping. */
static double rt_px_bytes(int pack, double w, double h, double d, GLenum format, GLenum type)
{
    rt_store st = rt_store_of(pack);
    double n, es, a = st.alignment > 0 ? st.alignment : 8, rowbytes, l, rows, skip;
    int bits = 0;
    if (w <= 0 || h <= 0 || d <= 0)
        return 0;
    switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED:
    case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: n = 1; break;
    case GL_LUMINANCE_ALPHA: n = 2; break;
    case GL_RGB: case GL_BGR: n = 3; break;
    default: n = 4; break;
    }
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: es = n; break;
    case GL_UNSIGNED_SHORT: case GL_SHORT: es = 2 * n; break;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: es = 4 * n; break;
    case GL_BITMAP: bits = 1; es = 0; break;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: es = 1; break;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: es = 2; break;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: es = 4; break;
    default: es = 32; break;
    }
    l = st.row_length > 0 ? st.row_length : w;
    if (bits) {
        rowbytes = ceil((l + 8) / 8.0 / a) * a + a;
        skip = rt_nonneg(st.skip_pixels) / 8.0 + 1;
    } else {
        rowbytes = ceil(es * l / a) * a + a;
        skip = rt_nonneg(st.skip_pixels) * es;
    }
    rows = rt_nonneg(st.skip_rows) + h;
    if (d > 1 || st.skip_images > 0) {
        double ih = st.image_height > 0 ? st.image_height : h;
        rows += (rt_nonneg(st.skip_images) + d) * (ih > h ? ih : h);
    }
    return rows * rowbytes + skip + a + 16;
}

/* Shrinks w, h, d (halving the largest) until the rectangle fits RT_CAP; 0 when it never does. */
static void rt_shrink(int pack, GLsizei *w, GLsizei *h, GLsizei *d, GLenum format, GLenum type)
{
    GLsizei one = 1, *dd = d ? d : &one;
    while (rt_px_bytes(pack, *w, *h, *dd, format, type) > (double)RT_CAP) {
        GLsizei *big = *w >= *h ? w : h;
        if (*dd > *big)
            big = dd;
        if (*big <= 1) {
            *w = 0;
            return;
        }
        *big = *big / 2;
    }
}

/* Work of a pixel rectangle in cost units (a 256-pixel block is one). */
static double rt_px_cost(double w, double h) { return w > 0 && h > 0 ? w * h / 256.0 : 0; }

static void rt_DrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, uint64_t key)
{
    rt_shrink(0, &w, &h, NULL, format, type);
    rt_fill(key, (size_t)rt_px_bytes(0, w, h, 1, format, type));
    rt_cost(rt_px_cost(w, h));
    glDrawPixels(w, h, format, type, rt_buf);
}

static void rt_ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type)
{
    rt_shrink(1, &w, &h, NULL, format, type);
    rt_cost(rt_px_cost(w, h));
    glReadPixels(x, y, w, h, format, type, rt_buf);
}

static void rt_Bitmap(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym,
                      uint64_t key)
{
    rt_shrink(0, &w, &h, NULL, GL_COLOR_INDEX, GL_BITMAP);
    rt_fill(key, (size_t)rt_px_bytes(0, w, h, 1, GL_COLOR_INDEX, GL_BITMAP));
    rt_cost(rt_px_cost(w, h));
    glBitmap(w, h, xo, yo, xm, ym, rt_buf);
}

static void rt_PolygonStipple(uint64_t key)
{
    double n = rt_px_bytes(0, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP);
    if (n > (double)RT_CAP)
        return;
    rt_fill(key, (size_t)n);
    glPolygonStipple(rt_buf);
}

static void rt_GetPolygonStipple(void)
{
    if (rt_px_bytes(1, 32, 32, 1, GL_COLOR_INDEX, GL_BITMAP) > (double)RT_CAP)
        return;
    glGetPolygonStipple(rt_buf);
}

/* Texture images: NULL when the data would not fit (allowed by section 3.8.1). */
static const void *rt_tex_data(GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                               uint64_t key)
{
    double n = rt_px_bytes(0, w, h, d, format, type);
    if (n > (double)RT_CAP || (key & 15) == 0)
        return NULL;
    rt_fill(key, (size_t)n);
    rt_cost(rt_px_cost(w, (double)h * d));
    return rt_buf;
}

static void rt_TexImage1D(GLenum t, GLint lv, GLint ifmt, GLsizei w, GLint b, GLenum f, GLenum ty,
                          uint64_t key)
{
    glTexImage1D(t, lv, ifmt, w, b, f, ty, rt_tex_data(w, 1, 1, f, ty, key));
}

static void rt_TexImage2D(GLenum t, GLint lv, GLint ifmt, GLsizei w, GLsizei h, GLint b, GLenum f,
                          GLenum ty, uint64_t key)
{
    glTexImage2D(t, lv, ifmt, w, h, b, f, ty, rt_tex_data(w, h, 1, f, ty, key));
}

static void rt_TexImage3D(GLenum t, GLint lv, GLint ifmt, GLsizei w, GLsizei h, GLsizei d, GLint b,
                          GLenum f, GLenum ty, uint64_t key)
{
    glTexImage3D(t, lv, ifmt, w, h, d, b, f, ty, rt_tex_data(w, h, d, f, ty, key));
}

/* Sub-images take no NULL: shrink instead. */
static void rt_TexSubImage1D(GLenum t, GLint lv, GLint x, GLsizei w, GLenum f, GLenum ty,
                             uint64_t key)
{
    GLsizei h = 1;
    rt_shrink(0, &w, &h, NULL, f, ty);
    rt_fill(key, (size_t)rt_px_bytes(0, w, 1, 1, f, ty));
    glTexSubImage1D(t, lv, x, w, f, ty, rt_buf);
}

static void rt_TexSubImage2D(GLenum t, GLint lv, GLint x, GLint y, GLsizei w, GLsizei h, GLenum f,
                             GLenum ty, uint64_t key)
{
    rt_shrink(0, &w, &h, NULL, f, ty);
    rt_fill(key, (size_t)rt_px_bytes(0, w, h, 1, f, ty));
    rt_cost(rt_px_cost(w, h));
    glTexSubImage2D(t, lv, x, y, w, h, f, ty, rt_buf);
}

static void rt_TexSubImage3D(GLenum t, GLint lv, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                             GLsizei d, GLenum f, GLenum ty, uint64_t key)
{
    rt_shrink(0, &w, &h, &d, f, ty);
    rt_fill(key, (size_t)rt_px_bytes(0, w, h, d, f, ty));
    rt_cost(rt_px_cost(w, (double)h * d));
    glTexSubImage3D(t, lv, x, y, z, w, h, d, f, ty, rt_buf);
}

/* The size of the image a texture level holds (for glGetTexImage): queried, 0 when unknown. */
static void rt_GetTexImage(GLenum t, GLint lv, GLenum f, GLenum ty)
{
    GLint w = 0, h = 0, d = 0;
    glGetTexLevelParameteriv(t, lv, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(t, lv, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(t, lv, GL_TEXTURE_DEPTH, &d);
    if (h < 1)
        h = 1;
    if (d < 1)
        d = 1;
    if (rt_px_bytes(1, w, h, d, f, ty) > (double)RT_CAP)
        return;
    glGetTexImage(t, lv, f, ty, rt_buf);
}

static void rt_GetCompressedTexImage(GLenum t, GLint lv)
{
    GLint n = 0;
    glGetTexLevelParameteriv(t, lv, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &n);
    if (n < 0 || (size_t)n > RT_CAP)
        return;
    glGetCompressedTexImage(t, lv, rt_buf);
}

/* Compressed images read imageSize bytes: at most RT_CAP of them. */
static const void *rt_sized(GLsizei n, uint64_t key)
{
    if (n > 0 && (size_t)n > RT_CAP)
        return NULL;
    rt_fill(key, n > 0 ? (size_t)n : 0);
    return rt_buf;
}

static void rt_CompressedTexImage1D(GLenum t, GLint lv, GLenum f, GLsizei w, GLint b, GLsizei n,
                                    uint64_t key)
{
    glCompressedTexImage1D(t, lv, f, w, b, n, rt_sized(n, key));
}

static void rt_CompressedTexImage2D(GLenum t, GLint lv, GLenum f, GLsizei w, GLsizei h, GLint b,
                                    GLsizei n, uint64_t key)
{
    glCompressedTexImage2D(t, lv, f, w, h, b, n, rt_sized(n, key));
}

static void rt_CompressedTexSubImage2D(GLenum t, GLint lv, GLint x, GLint y, GLsizei w, GLsizei h,
                                       GLenum f, GLsizei n, uint64_t key)
{
    const void *p = rt_sized(n, key);
    if (p)
        glCompressedTexSubImage2D(t, lv, x, y, w, h, f, n, p);
}

/* ---- buffer objects ---- */

static void rt_BufferData(GLenum t, GLsizeiptr n, GLenum usage, uint64_t key)
{
    glBufferData(t, n, rt_sized(n > INT_MAX ? INT_MAX : (GLsizei)n, key), usage);
}

static void rt_BufferSubData(GLenum t, GLintptr off, GLsizeiptr n, uint64_t key)
{
    if (n > 0 && (size_t)n > RT_CAP)
        n = (GLsizeiptr)RT_CAP;
    rt_fill(key, n > 0 ? (size_t)n : 0);
    glBufferSubData(t, off, n, rt_buf);
}

static void rt_GetBufferSubData(GLenum t, GLintptr off, GLsizeiptr n)
{
    if (n > 0 && (size_t)n > RT_CAP)
        n = (GLsizeiptr)RT_CAP;
    glGetBufferSubData(t, off, n, rt_buf);
}

/* Maps, writes what the mapping allows (at most 64 KiB), unmaps when asked to. */
static void rt_MapBuffer(GLenum t, GLenum access, int unmap, uint64_t key)
{
    unsigned char *p = (unsigned char *)glMapBuffer(t, access);
    if (p && access != GL_READ_ONLY) {
        GLint size = 0;
        uint64_t s = key;
        glGetBufferParameteriv(t, GL_BUFFER_SIZE, &size);
        for (GLint i = 0; i < size && i < 65536; i++)
            p[i] = (unsigned char)rt_next(&s);
    }
    if (unmap)
        glUnmapBuffer(t);
}

/* Pointers of vertex arrays: into rt_arr, or a small offset when a buffer object is bound. */
static const void *rt_arr_ptr(uint64_t key)
{
    size_t off = (size_t)(key % RT_ARR_OFFS) & ~(size_t)((key >> 40) & 1 ? 0 : 3);
    if (rt_geti(GL_ARRAY_BUFFER_BINDING, 0) != 0)
        return (const void *)(uintptr_t)((key >> 8) % 4096);
    return rt_arr + off;
}

static int rt_arrays_ok(void);

/* Whether the queries answer: not inside glBegin/glEnd, and a context is current. */
static int rt_outside_begin(void) { return rt_geti(GL_CLIENT_ACTIVE_TEXTURE, -7) != -7; }

/* Keeps rt_store_of's copy of the pixel store as it was before each call made outside
 * glBegin/glEnd. Inside, glGet cannot answer, yet a list compiled in GL_COMPILE_AND_EXECUTE still
 * reads client memory by the store there (luz and Mesa alike), so sizes come from this copy. */
static void rt_refresh_store(void)
{
    if (rt_outside_begin()) {
        rt_store_of(0);
        rt_store_of(1);
    }
}

/* Calls that can make an enabled array read a wild pointer (deleting a bound buffer object,
 * popping client state, enabling an array) are not made where the state cannot be read back, and
 * the answer of rt_arrays_ok is refreshed after them. */
static void rt_EnableClientState(GLenum cap)
{
    if (!rt_outside_begin())
        return;
    glEnableClientState(cap);
    rt_arrays_ok();
}

static void rt_DisableClientState(GLenum cap)
{
    glDisableClientState(cap);
    rt_arrays_ok();
}

static void rt_PopClientAttrib(void)
{
    if (!rt_outside_begin())
        return;
    glPopClientAttrib();
    rt_arrays_ok();
}

static GLsizei rt_stride(GLsizei stride) { return stride > RT_ARR_STRIDE_MAX ? RT_ARR_STRIDE_MAX : stride; }

static void rt_VertexPointer(GLint n, GLenum t, GLsizei st, uint64_t key) { glVertexPointer(n, t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_NormalPointer(GLenum t, GLsizei st, uint64_t key) { glNormalPointer(t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_ColorPointer(GLint n, GLenum t, GLsizei st, uint64_t key) { glColorPointer(n, t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_SecondaryColorPointer(GLint n, GLenum t, GLsizei st, uint64_t key) { glSecondaryColorPointer(n, t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_IndexPointer(GLenum t, GLsizei st, uint64_t key) { glIndexPointer(t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_FogCoordPointer(GLenum t, GLsizei st, uint64_t key) { glFogCoordPointer(t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_EdgeFlagPointer(GLsizei st, uint64_t key) { glEdgeFlagPointer(rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_TexCoordPointer(GLint n, GLenum t, GLsizei st, uint64_t key) { glTexCoordPointer(n, t, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }
static void rt_InterleavedArrays(GLenum f, GLsizei st, uint64_t key) { glInterleavedArrays(f, rt_stride(st), rt_arr_ptr(key)); rt_arrays_ok(); }

/* Whether every enabled client array reads rt_arr or a buffer object. Inside glBegin/glEnd the
 * queries fail; the context's last answer stands then (arrays cannot change there without an
 * error, and calls that could are not made there). */
static int rt_one_array_ok(GLenum array, GLenum binding, GLenum pointer)
{
    GLint b = -7;
    void *p = NULL;
    if (!glIsEnabled(array))
        return 1;
    glGetIntegerv(binding, &b);
    if (b == -7)
        return -1;
    if (b != 0)
        return 1;
    glGetPointerv(pointer, &p);
    return (unsigned char *)p >= rt_arr && (unsigned char *)p < rt_arr + RT_ARR_OFFS;
}

/* The last answer of rt_arrays_ok in the current context (0 for one never asked). */
static int *rt_arrays_last(void)
{
    static struct {
        void *id;
        int ok;
    } seen[RT_CONTEXTS];
    static int none;
    void *id = rt_context_id ? rt_context_id() : NULL;
    for (int i = 0; i < RT_CONTEXTS; i++)
        if (seen[i].id == id || !seen[i].id) {
            seen[i].id = id;
            return &seen[i].ok;
        }
    none = 0;
    return &none;
}

static int rt_arrays_ok(void)
{
    int *last = rt_arrays_last();
    static const GLenum a[][3] = {
        {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_POINTER},
        {GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY_POINTER},
        {GL_COLOR_ARRAY, GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_POINTER},
        {GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY_POINTER},
        {GL_INDEX_ARRAY, GL_INDEX_ARRAY_BUFFER_BINDING, GL_INDEX_ARRAY_POINTER},
        {GL_FOG_COORD_ARRAY, GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_FOG_COORD_ARRAY_POINTER},
        {GL_EDGE_FLAG_ARRAY, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY_POINTER},
    };
    GLint active = rt_geti(GL_CLIENT_ACTIVE_TEXTURE, -7), units = rt_geti(GL_MAX_TEXTURE_UNITS, 1);
    int ok = 1;
    if (active == -7)
        return *last;
    for (unsigned i = 0; i < sizeof a / sizeof a[0] && ok == 1; i++)
        ok = rt_one_array_ok(a[i][0], a[i][1], a[i][2]);
    for (GLint u = 0; u < units && u < 32 && ok == 1; u++) {
        glClientActiveTexture(GL_TEXTURE0 + u);
        ok = rt_one_array_ok(GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
                             GL_TEXTURE_COORD_ARRAY_POINTER);
    }
    glClientActiveTexture(active);
    if (ok < 0)
        return *last;
    *last = ok;
    return ok;
}

static GLsizei rt_count(GLint first, GLsizei count)
{
    if (first >= 0 && count > 0 && (int64_t)first + count > RT_ARR_VERTS)
        count = first >= RT_ARR_VERTS ? 0 : RT_ARR_VERTS - first;
    return count;
}

static void rt_ArrayElement(GLint i)
{
    if (rt_arrays_ok())
        glArrayElement(i);
}

static void rt_DrawArrays(GLenum mode, GLint first, GLsizei count)
{
    count = rt_count(first, count);
    if (!rt_arrays_ok())
        return;
    rt_cost(count / 2.0);
    glDrawArrays(mode, first, count);
}

static void rt_MultiDrawArrays(GLenum mode, GLsizei prims, uint64_t key)
{
    GLint *first = (GLint *)rt_buf;
    GLsizei *count = (GLsizei *)(rt_buf + 4096);
    uint64_t s = key;
    double total = 0;
    if (prims > 256)
        prims = 256;
    for (GLsizei i = 0; i < prims; i++) {
        first[i] = (GLint)rt_below(&s, RT_ARR_VERTS);
        count[i] = rt_count(first[i], (GLsizei)rt_below(&s, 2048) - ((rt_next(&s) & 31) == 0));
        if (total + count[i] > RT_ARR_VERTS)
            count[i] = 0; /* all the primitives together draw at most RT_ARR_VERTS vertices */
        total += count[i] > 0 ? count[i] : 0;
    }
    if (!rt_arrays_ok())
        return;
    rt_cost(total / 2.0);
    glMultiDrawArrays(mode, first, count, prims);
}

static unsigned rt_index_size(GLenum type)
{
    return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
}

/* Indices below RT_ARR_VERTS, in rt_buf at offset at; or, with an element buffer bound, the
 * buffer's own indices, read back and checked (a draw past rt_arr is skipped). */
static const void *rt_indices(GLenum type, GLsizei count, size_t at, uint64_t key, int *ok)
{
    uint64_t s = key;
    unsigned sz = rt_index_size(type);
    unsigned char *p = rt_buf + at;
    *ok = 1;
    if (count <= 0)
        return p;
    if (rt_geti(GL_ELEMENT_ARRAY_BUFFER_BINDING, 0) != 0) {
        uintptr_t off = (uintptr_t)(key % 256) * sz;
        memset(p, 0, (size_t)count * sz);
        glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, (GLintptr)off, (GLsizeiptr)count * sz, p);
        for (GLsizei i = 0; i < count; i++) {
            uint32_t v = sz == 1 ? p[i] : sz == 2 ? ((GLushort *)p)[i] : ((GLuint *)p)[i];
            if (v >= RT_ARR_VERTS)
                *ok = 0;
        }
        return (const void *)off;
    }
    for (GLsizei i = 0; i < count; i++) {
        uint32_t v = (uint32_t)rt_below(&s, (s & 7) ? 64 : RT_ARR_VERTS);
        if (sz == 1)
            p[i] = (GLubyte)v;
        else if (sz == 2)
            ((GLushort *)p)[i] = (GLushort)v;
        else
            ((GLuint *)p)[i] = v;
    }
    return p;
}

/* The indices of one element draw of at most RT_ARR_VERTS (*count shrunk to that) in *idx; 0 when
 * the draw would read past rt_arr. Its cost is counted. */
static int rt_element_draw(GLsizei *count, GLenum type, uint64_t key, const void **idx)
{
    int ok;
    if (*count > RT_ARR_VERTS)
        *count = RT_ARR_VERTS;
    *idx = rt_indices(type, *count, 0, key, &ok);
    if (!ok || !rt_arrays_ok())
        return 0;
    rt_cost(*count / 2.0);
    return 1;
}

static void rt_DrawElements(GLenum mode, GLsizei count, GLenum type, uint64_t key)
{
    const void *idx;
    if (rt_element_draw(&count, type, key, &idx))
        glDrawElements(mode, count, type, idx);
}

static void rt_DrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                 uint64_t key)
{
    const void *idx;
    if (rt_element_draw(&count, type, key, &idx))
        glDrawRangeElements(mode, start, end, count, type, idx);
}

static void rt_MultiDrawElements(GLenum mode, GLenum type, GLsizei prims, uint64_t key)
{
    GLsizei *count = (GLsizei *)(rt_buf + RT_CAP - 8192);
    const void **idx = (const void **)(rt_buf + RT_CAP - 4096);
    uint64_t s = key;
    double total = 0;
    if (prims > 64)
        prims = 64;
    for (GLsizei i = 0; i < prims; i++) {
        int ok;
        count[i] = (GLsizei)rt_below(&s, 1024) - ((rt_next(&s) & 31) == 0);
        if (total + count[i] > RT_ARR_VERTS)
            count[i] = 0;
        idx[i] = rt_indices(type, count[i], (size_t)i * 4096 * 4, rt_next(&s), &ok);
        total += count[i] > 0 ? count[i] : 0;
        if (!ok)
            return;
    }
    if (!rt_arrays_ok())
        return;
    rt_cost(total / 2.0);
    glMultiDrawElements(mode, count, type, idx, prims);
}

/* ---- evaluators ---- */

static int rt_map_k(GLenum target)
{
    switch (target) {
    case GL_MAP1_INDEX: case GL_MAP2_INDEX: case GL_MAP1_TEXTURE_COORD_1: case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2: case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3: case GL_MAP2_VERTEX_3: case GL_MAP1_NORMAL: case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3: case GL_MAP2_TEXTURE_COORD_3: return 3;
    default: return 4;
    }
}

/* Points of a map: (order-1)*stride + k values; strides too large for RT_CAP become k. */
static void *rt_map_points(GLenum target, GLint *stride, GLint order, GLint *stride2, GLint order2,
                           size_t elem, uint64_t key)
{
    double k = rt_map_k(target), n = k;
    if (order > 0 && *stride > 0)
        n += (double)(order - 1) * *stride;
    if (order2 > 0 && stride2 && *stride2 > 0)
        n += (double)(order2 - 1) * *stride2;
    if (n * elem > (double)RT_CAP) {
        *stride = (GLint)k;
        if (stride2)
            *stride2 = (GLint)k * (order > 0 && order < 64 ? order : 1);
        n = (double)RT_CAP / elem - 1;
    }
    rt_fill(key, (size_t)(n * elem));
    return rt_buf;
}

static void rt_Map1f(GLenum t, GLfloat u1, GLfloat u2, GLint st, GLint o, uint64_t key)
{
    const void *p = rt_map_points(t, &st, o, NULL, 0, sizeof(GLfloat), key);
    glMap1f(t, u1, u2, st, o, (const GLfloat *)p);
}

static void rt_Map1d(GLenum t, GLdouble u1, GLdouble u2, GLint st, GLint o, uint64_t key)
{
    const void *p = rt_map_points(t, &st, o, NULL, 0, sizeof(GLdouble), key);
    glMap1d(t, u1, u2, st, o, (const GLdouble *)p);
}

static void rt_Map2f(GLenum t, GLfloat u1, GLfloat u2, GLint us, GLint uo, GLfloat v1, GLfloat v2,
                     GLint vs, GLint vo, uint64_t key)
{
    const void *p = rt_map_points(t, &us, uo, &vs, vo, sizeof(GLfloat), key);
    glMap2f(t, u1, u2, us, uo, v1, v2, vs, vo, (const GLfloat *)p);
}

static void rt_Map2d(GLenum t, GLdouble u1, GLdouble u2, GLint us, GLint uo, GLdouble v1,
                     GLdouble v2, GLint vs, GLint vo, uint64_t key)
{
    const void *p = rt_map_points(t, &us, uo, &vs, vo, sizeof(GLdouble), key);
    glMap2d(t, u1, u2, us, uo, v1, v2, vs, vo, (const GLdouble *)p);
}

static GLint rt_span(GLint a, GLint b) { return (int64_t)b - a > 1024 ? (GLint)((int64_t)a + 1024) : b; }

static void rt_EvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    i2 = rt_span(i1, i2);
    rt_cost(((double)i2 - i1) / 2.0);
    glEvalMesh1(mode, i1, i2);
}

static void rt_EvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    i2 = rt_span(i1, i2);
    j2 = rt_span(j1, j2);
    rt_cost(((double)i2 - i1) * ((double)j2 - j1) / 2.0);
    glEvalMesh2(mode, i1, i2, j1, j2);
}

/* ---- pixel maps, names, selection and feedback ---- */

static void rt_PixelMapfv(GLenum map, GLsizei n, uint64_t key)
{
    rt_fill(key, n > 0 && (size_t)n * 4 < RT_CAP ? (size_t)n * 4 : RT_CAP);
    glPixelMapfv(map, n, (const GLfloat *)rt_buf);
}

static void rt_PixelMapuiv(GLenum map, GLsizei n, uint64_t key)
{
    rt_fill(key, n > 0 && (size_t)n * 4 < RT_CAP ? (size_t)n * 4 : RT_CAP);
    glPixelMapuiv(map, n, (const GLuint *)rt_buf);
}

static void rt_PixelMapusv(GLenum map, GLsizei n, uint64_t key)
{
    rt_fill(key, n > 0 && (size_t)n * 2 < RT_CAP ? (size_t)n * 2 : RT_CAP);
    glPixelMapusv(map, n, (const GLushort *)rt_buf);
}

/* n names, mostly small (so that they meet the objects made before), at most RT_NAMES_MAX. */
static GLuint *rt_names(GLsizei *n, uint64_t key)
{
    uint64_t s = key;
    GLuint *v = (GLuint *)rt_buf;
    if (*n > RT_NAMES_MAX)
        *n = RT_NAMES_MAX;
    for (GLsizei i = 0; i < *n; i++)
        v[i] = (rt_next(&s) & 15) ? (GLuint)rt_below(&s, 40) : (GLuint)rt_int(&s);
    return v;
}

static void rt_GenTextures(GLsizei n) { rt_names(&n, 0); glGenTextures(n, (GLuint *)rt_buf); }
static void rt_DeleteTextures(GLsizei n, uint64_t key) { GLuint *v = rt_names(&n, key); glDeleteTextures(n, v); }
static void rt_GenBuffers(GLsizei n) { rt_names(&n, 0); glGenBuffers(n, (GLuint *)rt_buf); }

static void rt_DeleteBuffers(GLsizei n, uint64_t key)
{
    GLuint *v = rt_names(&n, key);
    if (!rt_outside_begin())
        return;
    glDeleteBuffers(n, v);
    rt_arrays_ok();
}
static void rt_GenQueries(GLsizei n) { rt_names(&n, 0); glGenQueries(n, (GLuint *)rt_buf); }
static void rt_DeleteQueries(GLsizei n, uint64_t key) { GLuint *v = rt_names(&n, key); glDeleteQueries(n, v); }

static void rt_AreTexturesResident(GLsizei n, uint64_t key)
{
    GLuint *v = rt_names(&n, key);
    glAreTexturesResident(n, v, rt_buf + RT_CAP / 2);
}

static void rt_PrioritizeTextures(GLsizei n, uint64_t key)
{
    GLuint *v = rt_names(&n, key);
    uint64_t s = key;
    GLclampf *p = (GLclampf *)(rt_buf + RT_CAP / 2);
    for (GLsizei i = 0; i < n; i++)
        p[i] = (GLclampf)rt_real(&s);
    glPrioritizeTextures(n, v, p);
}

static void rt_SelectBuffer(GLsizei n)
{
    glSelectBuffer(n > RT_FEEDBACK_MAX ? RT_FEEDBACK_MAX : n, rt_select);
}

static void rt_FeedbackBuffer(GLsizei n, GLenum type)
{
    glFeedbackBuffer(n > RT_FEEDBACK_MAX ? RT_FEEDBACK_MAX : n, type, rt_feedback);
}

static void rt_GetString(GLenum name)
{
    const GLubyte *s = glGetString(name);
    if (s)
        rt_cost((double)strlen((const char *)s) / 1e6);
}

/* ---- display lists ---- */

#define RT_LISTS 512
#define RT_EDGES 32
typedef struct {
    GLuint name;
    int used, opaque;           /* opaque: more callees than RT_EDGES, never called */
    int sets_base;              /* calls glListBase */
    double own;
    int n;
    GLuint callee[RT_EDGES];
    double times[RT_EDGES];
} rt_list;

static rt_list rt_lists[RT_LISTS];
static int rt_lists_full;        /* a definition was not recorded: unknown lists are not called */
static rt_list rt_pending;       /* the list being compiled (name 0: none) */
static int rt_pending_exec;      /* compiled with GL_COMPILE_AND_EXECUTE */
static double rt_memo[RT_LISTS][65];
static unsigned rt_stamp[RT_LISTS][65], rt_gen;

static int rt_list_find(GLuint name)
{
    for (int i = 0; i < RT_LISTS; i++)
        if (rt_lists[i].used && rt_lists[i].name == name)
            return i;
    return -1;
}

static double rt_list_cost(GLuint name, int depth);

/* The most any defined list costs at this depth: the callee of a glCallLists whose names depend
 * on GL_LIST_BASE at execution time (recorded as name 0, which is never a list). */
static double rt_any_cost(int depth)
{
    static double memo[65];
    static unsigned stamp[65];
    double c = 1;
    if (stamp[depth] == rt_gen)
        return memo[depth];
    stamp[depth] = rt_gen;
    memo[depth] = 1e18; /* a cycle through the wildcard while computing it */
    for (int i = 0; i < RT_LISTS && c < 1e18; i++)
        if (rt_lists[i].used) {
            double ci = rt_list_cost(rt_lists[i].name, depth);
            if (ci > c)
                c = ci;
        }
    memo[depth] = c;
    return c;
}

/* The cost of calling list name with depth nesting levels left (saturating at 1e18). */
static double rt_list_cost(GLuint name, int depth)
{
    int i = rt_list_find(name);
    double c;
    if (depth <= 0)
        return 0;
    if (name == 0)
        return rt_any_cost(depth);
    if (i < 0)
        return rt_lists_full ? 1e18 : 1;
    if (rt_lists[i].opaque)
        return 1e18;
    if (rt_stamp[i][depth] == rt_gen)
        return rt_memo[i][depth];
    c = 1 + rt_lists[i].own;
    for (int e = 0; e < rt_lists[i].n && c < 1e18; e++)
        c += rt_lists[i].times[e] * rt_list_cost(rt_lists[i].callee[e], depth - 1);
    if (c > 1e18)
        c = 1e18;
    rt_stamp[i][depth] = rt_gen;
    rt_memo[i][depth] = c;
    return c;
}

static void rt_cost(double w)
{
    if (!(w > 0))
        return;
    if (rt_pending.name)
        rt_pending.own += w;
    if (!rt_pending.name || rt_pending_exec)
        rt_total += w;
}

static void rt_pending_call(GLuint name, double times)
{
    for (int e = 0; e < rt_pending.n; e++)
        if (rt_pending.callee[e] == name) {
            rt_pending.times[e] += times;
            return;
        }
    if (rt_pending.n == RT_EDGES) {
        rt_pending.opaque = 1;
        return;
    }
    rt_pending.callee[rt_pending.n] = name;
    rt_pending.times[rt_pending.n++] = times;
}

/* Whether calling these lists (names[i], times[i]) stays within the limits; records the calls
 * in the list being compiled when it does. */
static int rt_lists_allowed(const GLuint *names, const double *times, int n)
{
    double c = 0, pending = 0;
    rt_gen++;
    for (int i = 0; i < n; i++)
        c += times[i] * rt_list_cost(names[i], 64);
    if (rt_pending.name) {
        pending = 1 + rt_pending.own;
        for (int e = 0; e < rt_pending.n; e++)
            pending += rt_pending.times[e] * rt_list_cost(rt_pending.callee[e], 63);
        if (rt_pending.opaque || pending + c > RT_LIST_COST)
            return 0;
    }
    if (c > RT_LIST_COST || ((!rt_pending.name || rt_pending_exec) && rt_total + c > RT_TOTAL_COST))
        return 0;
    if (rt_pending.name)
        for (int i = 0; i < n; i++)
            rt_pending_call(names[i], times[i]);
    if (!rt_pending.name || rt_pending_exec)
        rt_total += c;
    return 1;
}

/* Each context compiles on its own: the compile of the current one is rt_pending, the others wait
 * here, keyed by rt_context_id() (set by rt_setup). */
static void *rt_active_context;
static struct {
    void *id;
    rt_list list;
    int exec;
} rt_waiting[RT_CONTEXTS];

static void rt_switch_compile(void)
{
    void *now = rt_context_id ? rt_context_id() : NULL;
    int i, free_slot = -1;
    if (now == rt_active_context)
        return;
    for (i = 0; i < RT_CONTEXTS; i++)
        if (!rt_waiting[i].id || rt_waiting[i].id == rt_active_context) {
            free_slot = i;
            break;
        }
    if (free_slot >= 0 && rt_active_context) {
        rt_waiting[free_slot].id = rt_active_context;
        rt_waiting[free_slot].list = rt_pending;
        rt_waiting[free_slot].exec = rt_pending_exec;
    }
    memset(&rt_pending, 0, sizeof rt_pending);
    rt_pending_exec = 0;
    for (i = 0; i < RT_CONTEXTS; i++)
        if (now && rt_waiting[i].id == now) {
            rt_pending = rt_waiting[i].list;
            rt_pending_exec = rt_waiting[i].exec;
            rt_waiting[i].id = NULL;
        }
    rt_active_context = now;
}

/* Follows GL_LIST_INDEX: a compile that ended (by any call) is recorded, one that began is
 * followed. Where the query fails (inside glBegin/glEnd, no context) nothing changes. */
static void rt_sync_compile(void)
{
    GLint now;
    rt_switch_compile();
    now = rt_geti(GL_LIST_INDEX, -7);
    if (now == -7 || (GLuint)now == rt_pending.name)
        return;
    if (rt_pending.name) {
        int i = rt_list_find(rt_pending.name);
        for (int j = 0; j < RT_LISTS && i < 0; j++)
            if (!rt_lists[j].used)
                i = j;
        if (i < 0)
            rt_lists_full = 1;
        else {
            rt_lists[i] = rt_pending;
            rt_lists[i].used = 1;
        }
    }
    memset(&rt_pending, 0, sizeof rt_pending);
    rt_pending.name = (GLuint)now;
    if (now)
        rt_pending_exec = rt_geti(GL_LIST_MODE, GL_COMPILE) == GL_COMPILE_AND_EXECUTE;
}

static void rt_NewList(GLuint name, GLenum mode)
{
    rt_sync_compile();
    glNewList(name, mode);
    rt_sync_compile();
}

static void rt_EndList(void)
{
    rt_sync_compile();
    glEndList();
    rt_sync_compile();
}

static int rt_base_setters(void)
{
    int n = rt_pending.sets_base;
    for (int i = 0; i < RT_LISTS; i++)
        n += rt_lists[i].used && rt_lists[i].sets_base;
    return n;
}

static void rt_ListBase(GLuint base)
{
    if (rt_pending.name)
        rt_pending.sets_base = 1;
    glListBase(base);
}

static void rt_DeleteLists(GLuint first, GLsizei range)
{
    int outside = rt_outside_begin(); /* inside glBegin/glEnd the lists stay */
    glDeleteLists(first, range);
    for (int i = 0; i < RT_LISTS && range > 0 && outside; i++)
        if (rt_lists[i].used && rt_lists[i].name >= first &&
            (int64_t)rt_lists[i].name - first < range)
            rt_lists[i].used = 0;
}

static void rt_CallList(GLuint name)
{
    double one = 1;
    rt_sync_compile();
    if (rt_lists_allowed(&name, &one, 1))
        glCallList(name);
}

/* glCallLists with n names of type, mostly small values (offsets from GL_LIST_BASE). */
static void rt_CallLists(GLsizei n, GLenum type, uint64_t key)
{
    static GLuint names[1024];
    static double times[1024];
    uint64_t s = key;
    GLint base = 0;
    int base_known = rt_geti_ok(GL_LIST_BASE, &base);
    unsigned char *p = rt_buf;
    int distinct = 0;
    rt_sync_compile();
    if (n > 1024)
        n = 1024;
    for (GLsizei i = 0; i < n; i++) {
        uint32_t v = (rt_next(&s) & 15) ? (uint32_t)rt_below(&s, 40) : (uint32_t)rt_int(&s);
        uint32_t name = v;
        switch (type) {
        case GL_BYTE: p[i] = (GLubyte)v; name = (uint32_t)(int32_t)(GLbyte)v; break;
        case GL_UNSIGNED_BYTE: p[i] = (GLubyte)v; name = (GLubyte)v; break;
        case GL_SHORT: ((GLshort *)p)[i] = (GLshort)v; name = (uint32_t)(int32_t)(GLshort)v; break;
        case GL_UNSIGNED_SHORT: ((GLushort *)p)[i] = (GLushort)v; name = (GLushort)v; break;
        case GL_INT: case GL_UNSIGNED_INT: ((GLuint *)p)[i] = v; break;
        case GL_FLOAT: ((GLfloat *)p)[i] = (GLfloat)v; name = (uint32_t)(GLfloat)v; break;
        case GL_2_BYTES: p[2 * i] = (GLubyte)(v >> 8); p[2 * i + 1] = (GLubyte)v; name = v & 0xFFFF; break;
        case GL_3_BYTES: p[3 * i] = (GLubyte)(v >> 16); p[3 * i + 1] = (GLubyte)(v >> 8); p[3 * i + 2] = (GLubyte)v; name = v & 0xFFFFFF; break;
        case GL_4_BYTES: p[4 * i] = (GLubyte)(v >> 24); p[4 * i + 1] = (GLubyte)(v >> 16); p[4 * i + 2] = (GLubyte)(v >> 8); p[4 * i + 3] = (GLubyte)v; break;
        default: break;
        }
        name += (uint32_t)base;
        if (rt_pending.name || rt_base_setters() || !base_known)
            name = 0; /* the base at execution time is not known here */
        {
            int e = 0;
            while (e < distinct && names[e] != name)
                e++;
            if (e == distinct) {
                names[distinct] = name;
                times[distinct++] = 0;
            }
            times[e] += 1;
        }
    }
    if (rt_lists_allowed(names, times, distinct))
        glCallLists(n, type, rt_buf);
}

/* ---- contexts ---- */

#define RT_W 128
#define RT_H 128
#ifndef RT_GLX
#include <GL/osmesa.h>
static OSMesaContext rt_ctx[2];
static unsigned char *rt_color[2];   /* RT_W x RT_H pixels of up to 16 bytes */

static void *rt_osmesa_context(void) { return (void *)OSMesaGetCurrentContext(); }

static void rt_setup(void)
{
    rt_init_memory();
    rt_context_id = rt_osmesa_context;
    rt_ctx[0] = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    rt_ctx[1] = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, rt_ctx[0]);
    rt_color[0] = (unsigned char *)calloc((size_t)RT_W * RT_H, 16);
    rt_color[1] = (unsigned char *)calloc((size_t)RT_W * RT_H, 16);
    if (!rt_ctx[0] || !rt_color[0] || !rt_color[1] ||
        !OSMesaMakeCurrent(rt_ctx[0], rt_color[0], GL_UNSIGNED_BYTE, RT_W, RT_H)) {
        fprintf(stderr, "fuzz: no OSMesa context\n");
        exit(3);
    }
}

/* A size for a buffer of RT_W x RT_H: at most that, or an invalid one. */
static GLsizei rt_osmesa_size(uint64_t *s, GLsizei max)
{
    static const GLsizei bad[] = {0, -1, INT_MIN};
    if (rt_next(s) & 7)
        return 1 + (GLsizei)rt_below(s, (unsigned)max);
    return bad[rt_below(s, 3)];
}

/* OSMesa calls other than the first MakeCurrent: op selects one, key draws its arguments. */
static void rt_osmesa(unsigned op, uint64_t key)
{
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT,
                                   GL_UNSIGNED_SHORT_5_6_5, GL_BYTE, 0x1234};
    static const GLint pnames[] = {OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE,
                                   OSMESA_ROW_LENGTH, OSMESA_Y_UP, OSMESA_MAX_WIDTH,
                                   OSMESA_MAX_HEIGHT, 0x1234, -1};
    uint64_t s = key;
    GLint v[4] = {0, 0, 0, 0};
    void *p = NULL;
    GLint w, h, bytes;
    unsigned c = rt_below(&s, 2);
    switch (op % 8) {
    case 0:
        OSMesaMakeCurrent(rt_ctx[0], rt_color[0], GL_UNSIGNED_BYTE, RT_W, RT_H);
        break;
    case 1: {
        GLenum type = types[rt_below(&s, 6)];
        w = rt_osmesa_size(&s, RT_W);
        h = rt_osmesa_size(&s, RT_H);
        if (rt_ctx[c])
            OSMesaMakeCurrent(rt_ctx[c], rt_color[c], type, w, h);
        break;
    }
    case 2:
        OSMesaPixelStore(rt_below(&s, 2) ? OSMESA_ROW_LENGTH : OSMESA_Y_UP,
                         (GLint)rt_below(&s, 20) - 2);
        break;
    case 3:
        OSMesaGetIntegerv(pnames[rt_below(&s, 10)], v);
        break;
    case 4:
        OSMesaGetColorBuffer(OSMesaGetCurrentContext(), &w, &h, &bytes, &p);
        break;
    case 5:
        OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &w, &h, &bytes, &p);
        break;
    case 6:
        OSMesaColorClamp((GLboolean)rt_below(&s, 2));
        break;
    default:
        if (OSMesaGetCurrentContext() == NULL)
            OSMesaMakeCurrent(rt_ctx[0], rt_color[0], GL_UNSIGNED_BYTE, RT_W, RT_H);
        break;
    }
    rt_sync_compile();
    rt_arrays_ok();
}

static int rt_finish(void)
{
    glFinish();
    fprintf(stderr, "fuzz: finished\n");
    return 0;
}
#endif

#endif
